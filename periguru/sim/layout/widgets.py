"""Layout of the body widgets: each `place_*` draws one widget at (x, y) within a width, adds its
ground-truth node and touch targets, and returns the height it took."""

from __future__ import annotations

from ...geometry import Box
from ..render.canvas import Canvas, Rect
from ..render.icons import spoken_name
from ..runtime.node import Node
from ..spec.model import Widget
from .context import LayoutContext

FULL_BLEED = {"list", "grid", "carousel", "chips", "divider"}
BODY_PAD_DP = 16
BODY_GAP_DP = 8


# ---------------------------------------------------------------- helpers shared by all widgets


def handler(ctx: LayoutContext, effects, context: dict | None = None):
    if not effects:
        return None
    context = dict(context or {})
    return lambda: ctx.ctl.run(effects, context)


_FROM_WIDGET = object()


def make_node(
    ctx: LayoutContext,
    widget: Widget | None,
    cls: str,
    vins: str,
    box: Box,
    ns: dict,
    text: str = "",
    context: dict | None = None,
    hit: Box | None = None,
    on_tap=_FROM_WIDGET,
    **flags,
) -> Node:
    """A node for a widget; its on_tap / on_long_press (or the given on_tap, None for none) make it
    interactive."""
    props = widget.props if widget is not None else {}
    desc = ctx.text_of(props.get("desc"), ns) if props.get("desc") is not None else flags.pop("desc", "")
    flags.pop("desc", None)
    tap = handler(ctx, props.get("on_tap"), context) if on_tap is _FROM_WIDGET else on_tap
    long_press = handler(ctx, props.get("on_long_press"), context) if flags.get("enabled", True) else None
    node = Node(
        cls=cls,
        vins=vins,
        bounds=box,
        text=text,
        content_desc=desc,
        resource_id=ctx.resource_id(props.get("id")),
        key=widget.key if widget else "",
        clickable=tap is not None,
        long_clickable=long_press is not None,
        on_tap=tap,
        on_long_press=long_press,
        hit=hit,
        **flags,
    )
    ctx.canvas.node(node)
    if tap is not None or long_press is not None:
        ctx.canvas.target(hit or box, tap, long_press, node)
    return node


def scratch(ctx: LayoutContext) -> LayoutContext:
    """A context drawing into a throwaway canvas: to measure a widget by laying it out."""
    other = LayoutContext.__new__(LayoutContext)
    other.__dict__.update(ctx.__dict__)
    other.canvas = Canvas(ctx.width, ctx.height)
    return other


def measure_height(ctx: LayoutContext, widget: Widget, width: float, ns: dict) -> float:
    return place(scratch(ctx), widget, 0, 0, width, ns)


def is_visible(ctx: LayoutContext, widget: Widget, ns: dict) -> bool:
    return ctx.truth(widget.props.get("visible"), ns, True)


# ---------------------------------------------------------------- stacking


def place_stack(
    ctx: LayoutContext,
    widgets: list[Widget],
    x: float,
    y: float,
    width: float,
    ns: dict,
    gap_dp: float = BODY_GAP_DP,
    inset_dp: float = 0,
) -> float:
    """Widgets top to bottom; full-bleed ones (lists, grids ...) ignore the inset."""
    top, first = y, True
    for widget in widgets:
        if not is_visible(ctx, widget, ns):
            continue
        if not first:
            y += ctx.px(gap_dp)
        inset = 0 if widget.type in FULL_BLEED else ctx.px(inset_dp)
        h = place(ctx, widget, x + inset, y, width - 2 * inset, ns)
        if h <= 0 and not first:
            y -= ctx.px(gap_dp)
        y += h
        first = False
    return y - top


def place(ctx: LayoutContext, widget: Widget, x: float, y: float, width: float, ns: dict) -> float:
    if not is_visible(ctx, widget, ns):
        return 0.0
    from . import lists

    function = PLACERS.get(widget.type) or getattr(lists, f"place_{widget.type}")
    return function(ctx, widget, x, y, width, ns)


# ---------------------------------------------------------------- leaf widgets


def place_text(ctx, widget, x, y, width, ns):
    p = widget.props
    style = p.get("style", "body")
    text = ctx.text_of(p.get("text"), ns)
    if not text:
        return 0.0
    m = ctx.measure(text, style, width, p.get("max_lines", 0), p.get("bold", False))
    role = p.get("color") or ("muted" if style in ("caption", "overline") else "default")
    box = ctx.draw_text(m, x, y, ctx.theme.color(role), width, p.get("align", "left"))
    make_node(ctx, widget, "android.widget.TextView", "Text", box, ns, text=text)
    return m.height


def place_image(ctx, widget, x, y, width, ns):
    p = widget.props
    w = min(width, ctx.px(p["width"])) if p.get("width") else width
    h = ctx.px(p.get("height", 200))
    if p.get("shape") == "circle":
        w = h = min(w, h)
    box = Box(x, y, x + w, y + h)
    shape = p.get("shape", "rounded")
    ctx.canvas.image(box, ctx.text_of(p["image"], ns), shape, ctx.radius(12) if shape == "rounded" else 0)
    make_node(ctx, widget, "android.widget.ImageView", "Image", box, ns)
    return h


def place_icon(ctx, widget, x, y, width, ns):
    p = widget.props
    size = ctx.px(p.get("size", 24))
    name = ctx.text_of(p["icon"], ns)
    clickable = bool(p.get("on_tap") or p.get("on_long_press"))
    outer = max(size, ctx.px(48)) if clickable else size
    cx, cy = x + outer / 2, y + outer / 2
    box = Box(cx - size / 2, cy - size / 2, cx + size / 2, cy + size / 2)
    ctx.canvas.icon(box, name, ctx.theme.color(p.get("color", "default")))
    hit = Box(x, y, x + outer, y + outer)
    node = make_node(
        ctx,
        widget,
        "android.widget.ImageButton" if clickable else "android.widget.ImageView",
        "Icon",
        box,
        ns,
        hit=hit,
        icon=name,
    )
    if not node.content_desc:
        node.content_desc = spoken_name(name)
    return outer


def icon_button(
    ctx: LayoutContext,
    spec: dict,
    cx: float,
    cy: float,
    ns: dict,
    color=None,
    size_dp: float = 24,
    resource: str | None = None,
    on_tap=None,
) -> Node | None:
    """A toolbar-style icon button centred at (cx, cy): 24 dp glyph, 48 dp touch target."""
    if spec.get("visible") is not None and not ctx.truth(spec["visible"], ns):
        return None
    name = ctx.text_of(spec["icon"], ns)
    size, target = ctx.px(size_dp), ctx.px(48)
    box = Box(cx - size / 2, cy - size / 2, cx + size / 2, cy + size / 2)
    ctx.canvas.icon(box, name, color or ctx.theme.on_surface)
    desc = ctx.text_of(spec.get("desc"), ns) if spec.get("desc") is not None else spoken_name(name)
    tap = on_tap or handler(ctx, spec.get("on_tap"), ns_context(ns))
    hit = Box(cx - target / 2, cy - target / 2, cx + target / 2, cy + target / 2)
    node = Node(
        "android.widget.ImageButton",
        "Icon",
        box,
        content_desc=desc,
        resource_id=ctx.resource_id(spec.get("id") or resource),
        clickable=tap is not None,
        on_tap=tap,
        hit=hit,
        icon=name,
    )
    ctx.canvas.node(node)
    if tap is not None:
        ctx.canvas.target(hit, tap, None, node)
    badge = ctx.text_of(spec.get("badge"), ns) if spec.get("badge") is not None else ""
    if badge and badge not in ("0", "False", "None"):
        draw_badge(ctx, badge, box.x1 - ctx.px(4), box.y0 - ctx.px(2))
    return node


def ns_context(ns: dict) -> dict:
    """The context names (item, index) of a namespace, for handlers created inside a list item."""
    return {k: ns[k] for k in ("item", "index") if k in ns}


def draw_badge(ctx: LayoutContext, text: str, x: float, y: float) -> Box:
    m = ctx.measure(text, "caption", bold=True)
    h = ctx.px(16)
    w = max(h, m.width + ctx.px(8))
    box = Box(x - w / 2, y, x + w / 2, y + h)
    ctx.canvas.rect(box, ctx.theme.error, h / 2)
    ctx.draw_text(m, box.x0, y + (h - m.height) / 2, (255, 255, 255), w, "center")
    ctx.canvas.node(Node("android.widget.TextView", "Text", box, text=text))
    return box


def _button_width(ctx, label: str, icon) -> float:
    m = ctx.measure(label, "label")
    return m.width + ctx.px(48) + (ctx.px(26) if icon else 0)


def place_text_button(ctx, widget, x, y, width, ns):
    return _button(ctx, widget, x, y, width, ns, "text")


def place_button(ctx, widget, x, y, width, ns):
    return _button(ctx, widget, x, y, width, ns, widget.props.get("style", "filled"))


def _button(ctx, widget, x, y, width, ns, style):
    p = widget.props
    label = ctx.text_of(p["label"], ns)
    icon = ctx.text_of(p["icon"], ns) if p.get("icon") is not None else ""
    enabled = ctx.truth(p.get("enabled"), ns, True)
    t = ctx.theme
    h = ctx.px(40)
    w = (
        width
        if p.get("full_width")
        else min(width, _button_width(ctx, label, icon) - (ctx.px(24) if style == "text" else 0))
    )
    box = Box(x, y + ctx.px(4), x + w, y + ctx.px(4) + h)
    fg = {"filled": t.on_primary, "danger": (255, 255, 255), "tonal": t.on_primary_container}.get(style, t.primary)
    if not enabled and style in ("filled", "danger", "tonal"):
        from ..render.themes import mix

        ctx.canvas.rect(box, mix(t.background, t.on_surface, 0.12), h / 2 * min(1.0, t.corner))
        style = "disabled"
    if style == "filled":
        ctx.canvas.rect(box, t.primary, h / 2 * min(1.0, t.corner))
    elif style == "danger":
        ctx.canvas.rect(box, t.error if not t.dark else (200, 60, 50), h / 2 * min(1.0, t.corner))
    elif style == "tonal":
        ctx.canvas.rect(box, t.primary_container, h / 2 * min(1.0, t.corner))
    elif style == "outlined":
        ctx.canvas.rect(
            box, t.background, h / 2 * min(1.0, t.corner), outline=t.outline, outline_width=max(1, ctx.px(1))
        )
    if not enabled:
        from ..render.themes import mix

        fg = mix(t.background, t.on_surface, 0.38)
    m = ctx.measure(label, "label", w)
    content = m.width + (ctx.px(26) if icon else 0)
    cx = box.x0 + (w - content) / 2
    if icon:
        s = ctx.px(18)
        ctx.canvas.icon(Box(cx, box.center.y - s / 2, cx + s, box.center.y + s / 2), icon, fg)
        cx += ctx.px(26)
    ctx.draw_text(m, cx, box.center.y - m.height / 2, fg)
    tap = handler(ctx, p.get("on_tap"), ns_context(ns)) if enabled else None
    make_node(
        ctx,
        widget,
        "android.widget.Button",
        "TextButton",
        box,
        ns,
        text=label,
        context=ns_context(ns),
        on_tap=tap,
        enabled=enabled,
        hit=Box(box.x0, y, box.x1, y + ctx.px(48)),
    )
    return ctx.px(48)


def place_text_field(ctx, widget, x, y, width, ns):
    p = widget.props
    t = ctx.theme
    style = p.get("style", "outlined")
    value = ns.get(p["var"])
    value = "" if value is None else str(value)
    focused = ctx.state.focus == widget.key
    hint = ctx.text_of(p.get("hint"), ns)
    multiline = p.get("multiline", False)
    pad = ctx.px(16)
    icon = ctx.text_of(p["icon"], ns) if p.get("icon") is not None else ("search" if style == "search" else "")
    text_x = x + pad + (ctx.px(36) if icon else 0)
    text_w = width - (text_x - x) - pad
    shown = "•" * len(value) if p.get("password") else value
    if not multiline:  # one line shows the end of the value: measure no more than a line can hold
        from ..render.fonts import MAX_LINE_CHARS

        shown = shown[-MAX_LINE_CHARS:]
    m = ctx.measure(shown, "body", text_w, 0 if multiline else 1) if shown else None
    if multiline:
        h = max(ctx.px(96), (m.height if m else 0) + ctx.px(32))
    else:
        h = ctx.px(48 if style == "search" else 56)
    box = Box(x, y, x + width, y + h)
    if style == "search":
        ctx.canvas.rect(
            box,
            t.surface_variant,
            h / 2 * min(1.0, t.corner),
            outline=t.primary if focused else None,
            outline_width=ctx.px(2) if focused else 0,
        )
    elif style == "filled":
        ctx.canvas.rect(box, t.surface_variant, ctx.radius(4), corners=(True, True, False, False))
        ctx.canvas.rect(
            Box(x, box.y1 - ctx.px(2 if focused else 1), box.x1, box.y1), t.primary if focused else t.outline
        )
    else:
        ctx.canvas.rect(
            box,
            t.background,
            ctx.radius(4),
            outline=t.primary if focused else t.outline,
            outline_width=ctx.px(2 if focused else 1),
        )
    if icon:
        s = ctx.px(24)
        cy = y + (h / 2 if not multiline else ctx.px(28))
        ctx.canvas.icon(Box(x + pad, cy - s / 2, x + pad + s, cy + s / 2), icon, t.muted)
    line_y = y + (h - ctx.px(22)) / 2 if not multiline else y + ctx.px(16)
    if m is not None:
        if not multiline:
            from ..render import fonts

            keep = fonts.largest_fitting(
                len(shown), lambda k: fonts.text_width(m.family, m.weight, m.size, shown[len(shown) - k :]) <= text_w
            )  # the longest tail that fits
            m = ctx.measure(shown[len(shown) - keep :], "body", text_w + 1, 1)
        ctx.draw_text(m, text_x, line_y, t.on_surface)
        end_x = text_x + (ctx.measure(m.lines[-1], "body").width if m.lines else 0)
        end_y = line_y + (len(m.lines) - 1) * m.line_height
    else:
        if hint:
            hm = ctx.measure(hint, "body", text_w, 1)
            ctx.draw_text(hm, text_x, line_y, t.muted)
        end_x, end_y = text_x, line_y
    if focused:
        ctx.canvas.rect(Box(end_x + ctx.px(1), end_y + ctx.px(1), end_x + ctx.px(3), end_y + ctx.px(21)), t.primary)
    info = {
        "var": p["var"],
        "on_submit": p.get("on_submit"),
        "multiline": multiline,
        "id": p.get("id") or "",
        "context": ns_context(ns),
    }
    make_node(
        ctx,
        widget,
        "android.widget.EditText",
        "EditText",
        box,
        ns,
        text=value,
        hint=hint,
        focused=focused,
        on_tap=lambda: ctx.ctl.focus(widget.key, info),
    )
    return h


def _checked(ctx, p, ns) -> bool:
    if p.get("var"):
        return bool(ns.get(p["var"]))
    return ctx.truth(p.get("checked"), ns, False)


def _toggle(ctx, p, ns):
    if p.get("var"):
        name = p["var"]
        extra = handler(ctx, p.get("on_tap"), ns_context(ns))

        def tap():
            ctx.ctl.toggle_var(name)
            if extra:
                extra()

        return tap
    return handler(ctx, p.get("on_tap"), ns_context(ns))


def place_checkbox(ctx, widget, x, y, width, ns):
    p, t = widget.props, ctx.theme
    checked = _checked(ctx, p, ns)
    h = ctx.px(48)
    s = ctx.px(18)
    bx, by = x + ctx.px(3), y + (h - s) / 2
    box = Box(bx, by, bx + s, by + s)
    if checked:
        ctx.canvas.rect(box, t.primary, ctx.px(2))
        ctx.canvas.icon(
            Box(bx + ctx.px(1), by + ctx.px(1), bx + s - ctx.px(1), by + s - ctx.px(1)), "check", t.on_primary
        )
    else:
        ctx.canvas.rect(box, t.background, ctx.px(2), outline=t.muted, outline_width=ctx.px(2))
    label = ctx.text_of(p.get("label"), ns)
    m = ctx.measure(label, "body", width - ctx.px(40), 2)
    tb = ctx.draw_text(m, x + ctx.px(36), y + (h - m.height) / 2, t.on_surface) if label else box
    bounds = Box(box.x0, min(box.y0, tb.y0), max(box.x1, tb.x1), max(box.y1, tb.y1))
    make_node(
        ctx,
        widget,
        "android.widget.CheckBox",
        "CheckedTextView",
        bounds,
        ns,
        text=label,
        checkable=True,
        checked=checked,
        on_tap=_toggle(ctx, p, ns),
        hit=Box(x, y, max(bounds.x1, x + ctx.px(48)), y + h),
    )
    return h


def place_switch(ctx, widget, x, y, width, ns):
    p, t = widget.props, ctx.theme
    checked = _checked(ctx, p, ns)
    h = ctx.px(56)
    tw, th = ctx.px(52), ctx.px(32)
    track = Box(x + width - tw, y + (h - th) / 2, x + width, y + (h + th) / 2)
    label = ctx.text_of(p.get("label"), ns)
    if label:
        m = ctx.measure(label, "body", width - tw - ctx.px(16), 2)
        box = ctx.draw_text(m, x, y + (h - m.height) / 2, t.on_surface)
        ctx.canvas.node(Node("android.widget.TextView", "Text", box, text=label))
    if checked:
        ctx.canvas.rect(track, t.primary, th / 2)
        d = ctx.px(24)
        cx = track.x1 - th / 2
        ctx.canvas.rect(
            Box(cx - d / 2, track.center.y - d / 2, cx + d / 2, track.center.y + d / 2), t.on_primary, d / 2
        )
    else:
        ctx.canvas.rect(track, t.surface_variant, th / 2, outline=t.outline, outline_width=ctx.px(2))
        d = ctx.px(16)
        cx = track.x0 + th / 2
        ctx.canvas.rect(Box(cx - d / 2, track.center.y - d / 2, cx + d / 2, track.center.y + d / 2), t.outline, d / 2)
    node = make_node(
        ctx,
        widget,
        "android.widget.Switch",
        "Switch",
        track,
        ns,
        checkable=True,
        checked=checked,
        on_tap=_toggle(ctx, p, ns),
        hit=Box(x, y, x + width, y + h),
    )
    if not node.content_desc:
        node.content_desc = label
    return h


def place_page_indicator(ctx, widget, x, y, width, ns):
    p = widget.props
    count = int(ctx.value(p["count"], ns) or 0)
    current = int(ns.get(p["var"]) or 0)
    return page_dots(ctx, widget, x, y, width, count, current, ns)


def page_dots(ctx, widget, x, y, width, count, current, ns) -> float:
    if count <= 0:
        return 0.0
    t = ctx.theme
    d, gap, wide = ctx.px(8), ctx.px(8), ctx.px(20)
    total = (count - 1) * (d + gap) + wide
    cx = x + (width - total) / 2
    h = ctx.px(16)
    top = y + (h - d) / 2
    x0 = cx
    for i in range(count):
        w = wide if i == current else d
        ctx.canvas.rect(Box(cx, top, cx + w, top + d), t.primary if i == current else t.outline, d / 2)
        cx += w + gap
    box = Box(x0 - ctx.px(4), top - ctx.px(4), cx - gap + ctx.px(4), top + d + ctx.px(4))
    make_node(ctx, widget, "android.view.View", "PageIndicator", box, ns, desc=f"Page {current + 1} of {count}")
    return h


def place_divider(ctx, widget, x, y, width, ns):
    ctx.canvas.rect(Box(x, y + ctx.px(4), x + width, y + ctx.px(4) + max(1, ctx.px(1))), ctx.theme.divider)
    return ctx.px(9)


def place_spacer(ctx, widget, x, y, width, ns):
    return ctx.px(widget.props.get("height", 16))


# ---------------------------------------------------------------- containers


def natural_width(ctx: LayoutContext, widget: Widget, ns: dict) -> float | None:
    """The width a widget wants in a row, or None when it should share the free width."""
    p = widget.props
    if p.get("flex"):
        return None
    if widget.type == "text":
        m = ctx.measure(ctx.text_of(p.get("text"), ns), p.get("style", "body"), bold=p.get("bold", False))
        return m.width + 1
    if widget.type == "icon":
        size = ctx.px(p.get("size", 24))
        return max(size, ctx.px(48)) if (p.get("on_tap") or p.get("on_long_press")) else size
    if widget.type in ("text_button", "button"):
        label = ctx.text_of(p["label"], ns)
        return _button_width(ctx, label, p.get("icon")) - (ctx.px(24) if widget.type == "text_button" else 0)
    if widget.type == "image":
        return ctx.px(p.get("width") or p.get("height", 64))
    if widget.type == "checkbox":
        return ctx.px(40) + ctx.measure(ctx.text_of(p.get("label"), ns), "body").width + 1
    return None


def place_row(ctx, widget, x, y, width, ns):
    p = widget.props
    kids = [c for c in widget.children if is_visible(ctx, c, ns)]
    if not kids:
        return 0.0
    gap = ctx.px(p.get("spacing", 8))
    wants = [natural_width(ctx, c, ns) for c in kids]
    fixed = sum(w for w in wants if w is not None) + gap * (len(kids) - 1)
    flex = [c.props.get("flex", 1.0) if w is None else 0 for c, w in zip(kids, wants)]
    free = max(0.0, width - fixed)
    widths = [w if w is not None else (free * f / sum(flex) if sum(flex) else 0) for w, f in zip(wants, flex)]
    scale = min(1.0, width / max(1.0, sum(widths) + gap * (len(kids) - 1)))
    widths = [w * scale for w in widths]
    heights = [measure_height(ctx, c, w, ns) for c, w in zip(kids, widths)]
    h = max(heights)
    spare = width - sum(widths) - gap * (len(kids) - 1)
    justify = p.get("justify", "start")
    if justify == "between" and len(kids) > 1:
        gap += spare / (len(kids) - 1)
        cx = x
    elif justify == "end":
        cx = x + spare
    else:
        cx = x
    for child, w, ch in zip(kids, widths, heights):
        top = y if p.get("align") == "top" else y + (h - ch) / 2
        place(ctx, child, cx, top, w, ns)
        cx += w + gap
    return h


def place_column(ctx, widget, x, y, width, ns):
    return place_stack(ctx, widget.children, x, y, width, ns, widget.props.get("spacing", 0))


def place_card(ctx, widget, x, y, width, ns):
    t = ctx.theme
    pad = ctx.px(16)
    at, target_at = ctx.canvas.mark(), len(ctx.canvas.targets)
    p = widget.props
    tap = handler(ctx, p.get("on_tap"), ns_context(ns))
    long_press = handler(ctx, p.get("on_long_press"), ns_context(ns))
    clickable = tap is not None or long_press is not None
    node = ctx.canvas.node(
        Node(
            "android.widget.LinearLayout" if clickable else "android.widget.FrameLayout",
            "ListItem" if clickable else "",
            Box(x, y, x + width, y + 1),
            key=widget.key,
            content_desc=ctx.text_of(p.get("desc"), ns),
            resource_id=ctx.resource_id(p.get("id")),
            clickable=tap is not None,
            long_clickable=long_press is not None,
            on_tap=tap,
            on_long_press=long_press,
        )
    )
    with ctx.canvas.parent(node):
        inner = place_stack(ctx, widget.children, x + pad, y + pad, width - 2 * pad, ns, 8)
    h = inner + 2 * pad
    node.bounds = Box(x, y, x + width, y + h)
    if clickable:
        children_targets = ctx.canvas.targets[target_at:]
        del ctx.canvas.targets[target_at:]
        ctx.canvas.target(node.bounds, tap, long_press, node)
        ctx.canvas.targets.extend(children_targets)
    ctx.canvas.insert(at, Rect(node.bounds, t.surface_variant, ctx.radius(12)))
    return h


PLACERS = {
    "text": place_text,
    "image": place_image,
    "icon": place_icon,
    "text_button": place_text_button,
    "button": place_button,
    "text_field": place_text_field,
    "checkbox": place_checkbox,
    "switch": place_switch,
    "page_indicator": place_page_indicator,
    "divider": place_divider,
    "spacer": place_spacer,
    "row": place_row,
    "column": place_column,
    "card": place_card,
}
