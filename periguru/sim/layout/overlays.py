"""What lies over the app: the side drawer, pop-ups, the soft keyboard and toasts."""

from __future__ import annotations

from ...geometry import Box
from ..render.canvas import Rect
from ..runtime.keyboard import keyboard_height, keyboard_keys
from ..runtime.node import Node
from ..spec.model import Effect
from .context import LayoutContext
from .widgets import place_stack

SCRIM_ALPHA = 0.32


def drawer(ctx: LayoutContext, spec: dict, top: float, bottom: float) -> None:
    t = ctx.theme
    area = Box(0, top, ctx.width, bottom)
    ctx.canvas.rect(area, t.scrim, alpha=SCRIM_ALPHA)
    close = lambda: ctx.ctl.run([Effect("drawer", "close")])
    ctx.canvas.target(area, close, None, None)
    w = min(ctx.width * 0.82, ctx.px(360))
    panel = Box(0, top, w, bottom)
    ctx.canvas.rect(panel, t.surface, ctx.radius(16), corners=(False, True, True, False))
    ctx.canvas.blocker(panel)
    node = ctx.canvas.node(
        Node(
            "com.google.android.material.navigation.NavigationView",
            "Drawer",
            panel,
            resource_id=ctx.resource_id("navigation_drawer"),
        )
    )
    y = top + ctx.px(24)
    pad = ctx.px(28)
    with ctx.canvas.parent(node):
        header = spec.get("header") or {}
        picture = (
            ctx.text_of(header.get("avatar") or header.get("image"))
            if (header.get("avatar") or header.get("image"))
            else ""
        )
        if picture:
            s = ctx.px(56)
            box = Box(pad, y, pad + s, y + s)
            ctx.canvas.image(box, picture, "circle" if header.get("avatar") else "rounded", ctx.radius(8))
            ctx.canvas.node(Node("android.widget.ImageView", "Image", box))
            y += s + ctx.px(12)
        for name, style, color in (("title", "title", t.on_surface), ("subtitle", "body_small", t.muted)):
            text = ctx.text_of(header.get(name)) if header.get(name) is not None else ""
            if text:
                m = ctx.measure(text, style, w - 2 * pad, 1)
                box = ctx.draw_text(m, pad, y, color)
                ctx.canvas.node(Node("android.widget.TextView", "Text", box, text=text))
                y += m.height + ctx.px(2)
        if header:
            y += ctx.px(12)
            ctx.canvas.rect(Box(pad, y, w - pad, y + max(1, ctx.px(1))), t.divider)
            y += ctx.px(12)
        for item in spec["items"]:
            h = ctx.px(56)
            row = Box(ctx.px(12), y, w - ctx.px(12), y + h)
            selected = ctx.truth(item.get("selected"), None, False)
            if selected:
                ctx.canvas.rect(row, t.primary_container, h / 2 * min(1.0, t.corner))
            label = ctx.text_of(item["label"])
            effects = [Effect("drawer", "close")] + (item.get("on_tap") or [])
            tap = lambda effects=effects: ctx.ctl.run(effects)
            icon = ctx.text_of(item["icon"]) if item.get("icon") is not None else None
            colors = (t.on_primary_container, t.on_primary_container) if selected else (t.muted, t.on_surface)
            _icon_and_label_row(
                ctx,
                row,
                tap,
                pad,
                w - pad,
                icon,
                label,
                "label",
                colors,
                "android.widget.CheckedTextView",
                ctx.resource_id(item.get("id")),
                selected,
            )
            y += h


def modal(ctx: LayoutContext, name: str, spec: dict, context: dict, top: float, bottom: float) -> None:
    t = ctx.theme
    ns = {**ctx.ns, **context}
    style = spec.get("style", "dialog")
    dismissable = spec.get("dismissable", True)
    area = Box(0, top, ctx.width, bottom)
    ctx.canvas.rect(Box(0, 0, ctx.width, ctx.height), t.scrim, alpha=SCRIM_ALPHA)
    ctx.canvas.target(
        Box(0, 0, ctx.width, ctx.height), (lambda: ctx.ctl.run([Effect("close")])) if dismissable else None, None, None
    )
    if style == "sheet":
        w, pad = ctx.width, ctx.px(24)
    elif style == "menu":
        w, pad = min(ctx.width - ctx.px(64), ctx.px(300)), ctx.px(0)
    else:
        w, pad = min(ctx.width - ctx.px(48), ctx.px(560)), ctx.px(24)
    x0 = (ctx.width - w) / 2
    surface = t.surface if t.dark else (255, 255, 255) if not t.dark else t.surface
    # Lay the content out in a scratch pass to know the height, then for real.
    from .widgets import scratch

    trial = scratch(ctx)
    height = _modal_content(trial, spec, ns, x0, 0, w, pad, style)
    if style == "sheet":
        y0 = bottom - height
    else:
        y0 = max(top + ctx.px(16), area.center.y - height / 2)
    box = Box(x0, y0, x0 + w, y0 + height)
    radius = ctx.radius(4) if style == "menu" else ctx.radius(28)
    corners = (True, True, False, False) if style == "sheet" else (True, True, True, True)
    ctx.canvas.rect(
        Box(box.x0, box.y0 + ctx.px(2), box.x1, box.y1 + ctx.px(3)), (0, 0, 0), radius, alpha=0.15, corners=corners
    )
    ctx.canvas.rect(box, surface, radius, corners=corners)
    ctx.canvas.blocker(box)
    node = ctx.canvas.node(
        Node("android.widget.FrameLayout", "Modal", box, resource_id="android:id/content", key=f"modal/{name}")
    )
    with ctx.canvas.parent(node):
        _modal_content(ctx, spec, ns, x0, y0, w, pad, style)


def _modal_content(
    ctx: LayoutContext, spec: dict, ns: dict, x0: float, y0: float, w: float, pad: float, style: str
) -> float:
    t = ctx.theme
    y = y0 + (ctx.px(8) if style == "menu" else pad)
    if style == "sheet":
        ctx.canvas.rect(
            Box(x0 + w / 2 - ctx.px(16), y0 + ctx.px(12), x0 + w / 2 + ctx.px(16), y0 + ctx.px(16)),
            t.outline,
            ctx.px(2),
        )
        y += ctx.px(4)
    inner = w - 2 * max(pad, ctx.px(16) if style == "menu" else pad)
    tx = x0 + max(pad, ctx.px(16) if style == "menu" else pad)
    title = ctx.text_of(spec.get("title"), ns) if spec.get("title") is not None else ""
    if title:
        m = ctx.measure(title, "subtitle" if style == "menu" else "headline", inner, 2)
        box = ctx.draw_text(m, tx, y, t.on_surface)
        ctx.canvas.node(Node("android.widget.TextView", "Text", box, text=title, resource_id="android:id/alertTitle"))
        y += m.height + ctx.px(12 if style != "menu" else 4)
    text = ctx.text_of(spec.get("text"), ns) if spec.get("text") is not None else ""
    if text:
        m = ctx.measure(text, "body_small", inner)
        box = ctx.draw_text(m, tx, y, t.muted)
        ctx.canvas.node(Node("android.widget.TextView", "Text", box, text=text, resource_id="android:id/message"))
        y += m.height + ctx.px(16)
    if spec.get("body"):
        y += place_stack(ctx, spec["body"], tx, y, inner, ns, 8) + ctx.px(16)
    context = {k: ns[k] for k in ("item", "index") if k in ns}
    for option in spec.get("options") or []:
        h = ctx.px(48 if style == "menu" else 52)
        row = Box(
            x0 + (0 if style == "menu" else pad - ctx.px(8)),
            y,
            x0 + w - (0 if style == "menu" else pad - ctx.px(8)),
            y + h,
        )
        label = ctx.text_of(option["label"], ns)
        tap = lambda option=option: ctx.ctl.choose(option.get("on_tap") or [], context)
        icon = ctx.text_of(option["icon"], ns) if option.get("icon") is not None else None
        _icon_and_label_row(
            ctx,
            row,
            tap,
            tx,
            x0 + w - ctx.px(16),
            icon,
            label,
            "item_title",
            (t.muted, t.on_surface),
            "android.widget.TextView",
            ctx.resource_id(option.get("id")),
        )
        y += h
    buttons = spec.get("buttons") or []
    if buttons:
        y += ctx.px(8)
        h = ctx.px(40)
        x = x0 + w - pad
        for button in reversed(buttons):
            label = ctx.text_of(button["label"], ns)
            m = ctx.measure(label, "label")
            bw = m.width + ctx.px(24 if button.get("style", "text") == "text" else 48)
            box = Box(x - bw, y, x, y + h)
            bstyle = button.get("style", "text")
            if bstyle == "filled":
                ctx.canvas.rect(box, t.primary, h / 2 * min(1.0, t.corner))
                fg = t.on_primary
            elif bstyle == "danger":
                fg = t.error
            else:
                fg = t.primary
            ctx.draw_text(m, box.x0, box.center.y - m.height / 2, fg, bw, "center")
            tap = lambda button=button: ctx.ctl.choose(button.get("on_tap") or [], context)
            bnode = ctx.canvas.node(
                Node(
                    "android.widget.Button",
                    "TextButton",
                    box,
                    text=label,
                    clickable=True,
                    on_tap=tap,
                    resource_id=ctx.resource_id(button.get("id")),
                )
            )
            ctx.canvas.target(Box(box.x0, box.y0 - ctx.px(4), box.x1, box.y1 + ctx.px(4)), tap, None, bnode)
            x -= bw + ctx.px(8)
        y += h
    y += ctx.px(8) if style == "menu" else pad
    return y - y0


def _icon_and_label_row(
    ctx: LayoutContext,
    row: Box,
    tap,
    x: float,
    right: float,
    icon: str | None,
    label: str,
    style: str,
    colors: tuple,
    label_class: str,
    resource_id: str,
    selected: bool = False,
) -> None:
    """One tappable row of a drawer or a pop-up menu: an optional icon, then its label up to `right`."""
    icon_color, text_color = colors
    row_node = ctx.canvas.node(
        Node(
            "android.widget.LinearLayout",
            "",
            row,
            clickable=True,
            selected=selected,
            resource_id=resource_id,
            on_tap=tap,
        )
    )
    ctx.canvas.target(row, tap, None, row_node)
    with ctx.canvas.parent(row_node):
        if icon is not None:
            s = ctx.px(24)
            ib = Box(x, row.center.y - s / 2, x + s, row.center.y + s / 2)
            ctx.canvas.icon(ib, icon, icon_color)
            ctx.canvas.node(Node("android.widget.ImageView", "Icon", ib, content_desc=label, icon=icon))
            x += s + ctx.px(16)
        m = ctx.measure(label, style, right - x, 1)
        tb = ctx.draw_text(m, x, row.center.y - m.height / 2, text_color)
        ctx.canvas.node(Node(label_class, "Text", tb, text=label))


def keyboard(ctx: LayoutContext, bottom: float) -> Box:
    t = ctx.theme
    h = keyboard_height(ctx.dp)
    box = Box(0, bottom - h, ctx.width, bottom)
    ctx.canvas.rect(box, t.keyboard)
    ctx.canvas.blocker(box)
    state = ctx.state.keyboard
    node = ctx.canvas.node(
        Node(
            "android.inputmethodservice.KeyboardView",
            "Keyboard",
            box,
            resource_id="com.google.android.inputmethod.latin:id/keyboard_view",
        )
    )
    gap = ctx.px(3)
    with ctx.canvas.parent(node):
        for key in keyboard_keys(ctx.width, box.y0, ctx.dp, state.page, state.shift):
            face = Box(key.box.x0 + gap, key.box.y0 + gap * 1.5, key.box.x1 - gap, key.box.y1 - gap * 1.5)
            special = not key.is_char or key.code in ",."
            color = t.key_special if special and key.code != "space" else t.key
            if key.code == "enter":
                color = t.primary
            if key.code == "shift" and state.shift:
                color = t.primary_container
            ctx.canvas.rect(face, color, ctx.px(6))
            fg = t.on_primary if key.code == "enter" else t.key_text
            icon = {
                "shift": "keyboard_capslock" if state.shift else "keyboard_arrow_up",
                "backspace": "backspace",
                "enter": "keyboard_return",
            }.get(key.code)
            if icon:
                s = ctx.px(24)
                c = face.center
                ctx.canvas.icon(Box(c.x - s / 2, c.y - s / 2, c.x + s / 2, c.y + s / 2), icon, fg)
            elif key.label:
                m = ctx.measure(key.label, "label" if len(key.label) > 1 else "key")
                ctx.draw_text(m, face.x0, face.center.y - m.height / 2, fg, face.width, "center")
            tap = lambda code=key.code: ctx.ctl.press_key(code)
            desc = {
                "space": "Space",
                "shift": "Shift",
                "backspace": "Delete",
                "enter": "Enter",
                "symbols": "Symbols",
                "letters": "Letters",
            }.get(key.code, "")
            knode = ctx.canvas.node(
                Node(
                    "android.inputmethodservice.Keyboard$Key",
                    "",
                    face,
                    text=key.label,
                    content_desc=desc or key.label,
                    clickable=True,
                    on_tap=tap,
                    hit=key.box,
                )
            )
            ctx.canvas.target(key.box, tap, None, knode)
    return box


def toast(ctx: LayoutContext, text: str, bottom: float) -> None:
    t = ctx.theme
    m = ctx.measure(text, "body_small", ctx.width - ctx.px(96), 2)
    w, h = m.width + ctx.px(32), m.height + ctx.px(24)
    box = Box((ctx.width - w) / 2, bottom - ctx.px(64) - h, (ctx.width + w) / 2, bottom - ctx.px(64))
    ctx.canvas.add(Rect(box, t.toast, h / 2 if m.height < ctx.px(30) else ctx.px(16)))
    tb = ctx.draw_text(m, box.x0 + ctx.px(16), box.y0 + ctx.px(12), t.on_toast)
    ctx.canvas.node(Node("android.widget.Toast", "Text", tb, text=text))
