"""Layout of the repeated widgets: lists (vertical and horizontal), grids, chips and carousels."""

from __future__ import annotations

from ...geometry import Box
from ..render.canvas import Rect, ScrollArea
from ..render.icons import spoken_name
from ..runtime.node import Node
from ..spec.model import Widget
from .context import LayoutContext
from .widgets import draw_badge, handler, icon_button, make_node, page_dots

PAD_DP = 16
GRID_ICON_BAND_DP = 44  # a grid item's icon (when it has no image) and the space around it
TRAILING_DP = 40  # from the right padding to the left edge of a trailing button's touch area


def items_of(ctx: LayoutContext, widget: Widget, ns: dict) -> list[dict]:
    """The records a list shows, after its filter and limit, each with its item namespace."""
    p = widget.props
    records = ctx.value(p["items"], ns) if p.get("items") is not None else None
    if records is None:
        records = []
    if not isinstance(records, list):
        from ..errors import SpecError

        raise SpecError(f"`{p['items'].source}` gave {type(records).__name__}, not a list", widget.file, widget.line)
    shown = []
    for record in records:
        if p.get("filter") is not None and not ctx.truth(p["filter"], {**ns, "item": record}):
            continue
        shown.append(record)
        if p.get("limit") and len(shown) >= p["limit"]:
            break
    return [{**ns, "item": record, "index": i} for i, record in enumerate(shown)]


def _item_text(ctx, item: dict, name: str, ins: dict) -> str:
    return ctx.text_of(item.get(name), ins) if item.get(name) is not None else ""


def _item_node(ctx, widget, box: Box, ins: dict, cls: str = "android.widget.LinearLayout") -> Node:
    p = widget.props
    context = {"item": ins["item"], "index": ins["index"]}
    tap = handler(ctx, p.get("on_tap"), context)
    long_press = handler(ctx, p.get("on_long_press"), context)
    node = Node(
        cls,
        "ListItem",
        box,
        clickable=tap is not None,
        long_clickable=long_press is not None,
        list_id=p.get("id") or "",
        index=ins["index"],
        key=f"{widget.key}#{ins['index']}",
        resource_id=ctx.resource_id(f"{p['id']}_item") if p.get("id") else "",
        on_tap=tap,
        on_long_press=long_press,
    )
    ctx.canvas.node(node)
    if tap or long_press:
        ctx.canvas.target(box, tap, long_press, node)
    return node


def _text_node(ctx, m, x, y, color, width=None, align="left", text: str | None = None) -> Node:
    """Draw measured text; the node carries the full text even when the lines were ellipsized."""
    box = ctx.draw_text(m, x, y, color, width, align)
    return ctx.canvas.node(
        Node("android.widget.TextView", "Text", box, text=text if text is not None else " ".join(m.lines))
    )


def _leading(ctx, item: dict, ins: dict, x: float, cy: float, size_dp: float, kind_hint: str) -> float:
    """Draw the leading avatar / image / icon centred on cy; return the width used (0 if none)."""
    t = ctx.theme
    if item.get("avatar") is not None and _item_text(ctx, item, "avatar", ins):
        s = ctx.px(40 if kind_hint == "plain" else 48)
        box = Box(x, cy - s / 2, x + s, cy + s / 2)
        ctx.canvas.image(box, _item_text(ctx, item, "avatar", ins), "circle")
        ctx.canvas.node(Node("android.widget.ImageView", "Image", box))
        return s
    if item.get("image") is not None and _item_text(ctx, item, "image", ins):
        s = ctx.px(size_dp)
        box = Box(x, cy - s / 2, x + s, cy + s / 2)
        ctx.canvas.image(box, _item_text(ctx, item, "image", ins), "rounded", ctx.radius(8))
        ctx.canvas.node(Node("android.widget.ImageView", "Image", box))
        return s
    if item.get("icon") is not None and _item_text(ctx, item, "icon", ins):
        s = ctx.px(24)
        box = Box(x + ctx.px(8), cy - s / 2, x + ctx.px(8) + s, cy + s / 2)
        name = _item_text(ctx, item, "icon", ins)
        ctx.canvas.icon(box, name, t.muted)
        ctx.canvas.node(Node("android.widget.ImageView", "Icon", box, content_desc=name.replace("_", " "), icon=name))
        return ctx.px(40)
    return 0.0


def _badge_text(ctx, item, ins) -> str:
    text = _item_text(ctx, item, "badge", ins)
    return "" if text in ("", "0", "None", "False") else text


# ---------------------------------------------------------------- vertical lists


def _list_node(ctx, widget, android_class: str, bounds: Box, **extra) -> Node:
    """The ground-truth node of a list or grid; its items become its children."""
    list_id = widget.props.get("id")
    return ctx.canvas.node(
        Node(
            android_class,
            "List",
            bounds,
            resource_id=ctx.resource_id(list_id),
            key=widget.key,
            list_id=list_id or "",
            **extra,
        )
    )


def place_list(ctx, widget, x, y, width, ns):
    if widget.props.get("orientation") == "horizontal":
        return _horizontal_list(ctx, widget, x, y, width, ns)
    p = widget.props
    rows = items_of(ctx, widget, ns)
    style = p.get("style", "plain")
    node = _list_node(ctx, widget, "androidx.recyclerview.widget.RecyclerView", Box(x, y, x + width, y + 1))
    top = y
    with ctx.canvas.parent(node):
        if not rows:
            return _empty(ctx, widget, x, y, width, ns, node)
        divider = p.get("divider", style != "card")
        for i, ins in enumerate(rows):
            if style == "card":
                y += ctx.px(12) if i else ctx.px(4)
                y += _card_item(ctx, widget, ins, x + ctx.px(PAD_DP), y, width - 2 * ctx.px(PAD_DP))
            else:
                y += _row_item(ctx, widget, ins, x, y, width, style)
                if divider and i < len(rows) - 1:
                    inset = ctx.px(PAD_DP)
                    ctx.canvas.rect(Box(x + inset, y, x + width - inset, y + max(1, ctx.px(1))), ctx.theme.divider)
    node.bounds = Box(x, top, x + width, max(y, top + 1))
    return y - top


def _empty(ctx, widget, x, y, width, ns, node):
    text = ctx.text_of(widget.props.get("empty"), ns) or "Nothing here"
    m = ctx.measure(text, "body", width - 2 * ctx.px(PAD_DP), 2)
    _text_node(ctx, m, x, y + ctx.px(32), ctx.theme.muted, width, "center", text=text)
    h = m.height + ctx.px(64)
    node.bounds = Box(x, y, x + width, y + h)
    return h


def _row_item(ctx, widget, ins, x, y, width, style) -> float:
    t = ctx.theme
    item = widget.props.get("item", {})
    pad = ctx.px(PAD_DP)
    title = _item_text(ctx, item, "title", ins)
    subtitle = _item_text(ctx, item, "subtitle", ins)
    meta = _item_text(ctx, item, "meta", ins)
    badge = _badge_text(ctx, item, ins)
    has_trailing = item.get("trailing") is not None
    media = style == "media"
    image_w = ctx.px(88) if media and _item_text(ctx, item, "image", ins) else 0
    lead_w = 0 if media else _leading_width(ctx, item, ins)
    text_x = x + pad + (lead_w + ctx.px(16) if lead_w else 0)
    right = x + width - pad - (image_w + ctx.px(16) if image_w else 0)
    side_w = 0.0
    # A trailing button (shown unless there is a badge) and the meta text sit side by side.
    beside = not media and has_trailing and not badge and bool(meta)
    if not media:
        meta_w = ctx.measure(meta, "caption").width if meta else 0
        side_w = max(meta_w, ctx.px(24) if badge else 0, ctx.px(40) if has_trailing else 0)
        if beside:
            side_w = meta_w + ctx.px(TRAILING_DP)
    text_w = max(ctx.px(40), right - text_x - (side_w + ctx.px(12) if side_w else 0))
    tm = ctx.measure(title, "item_title_bold" if media else "item_title", text_w, 2 if media else 1)
    sm = ctx.measure(subtitle, "body_small", text_w, 1 if media else 2) if subtitle else None
    mm = ctx.measure(meta, "caption", text_w, 1) if (meta and media) else None
    text_h = tm.height + (sm.height + ctx.px(2) if sm else 0) + (mm.height + ctx.px(6) if mm else 0)
    if media and has_trailing:
        text_h = max(text_h, tm.height + (sm.height if sm else 0) + ctx.px(40))
    min_h = ctx.px(56 if not subtitle else 72)
    if media:
        min_h = max(min_h, image_w + ctx.px(24))
    h = max(min_h, text_h + ctx.px(24))
    box = Box(x, y, x + width, y + h)
    if not ctx.canvas.visible(box):
        _item_node(ctx, widget, box, ins)
        return h
    node = _item_node(ctx, widget, box, ins)
    with ctx.canvas.parent(node):
        cy = y + h / 2
        if lead_w:
            _leading(ctx, item, ins, x + pad, cy, 56, style)
        ty = y + (h - text_h) / 2
        _text_node(ctx, tm, text_x, ty, t.on_surface, text=title)
        ty += tm.height + ctx.px(2)
        if sm:
            _text_node(ctx, sm, text_x, ty, t.muted, text=subtitle)
            ty += sm.height + ctx.px(6)
        if mm:
            _text_node(ctx, mm, text_x, ty, t.muted, text=meta)
        if image_w:
            box = Box(x + width - pad - image_w, cy - image_w / 2, x + width - pad, cy + image_w / 2)
            ctx.canvas.image(box, _item_text(ctx, item, "image", ins), "rounded", ctx.radius(8))
            ctx.canvas.node(Node("android.widget.ImageView", "Image", box))
        if media:
            if has_trailing:
                icon_button(ctx, item["trailing"], right - ctx.px(12), y + h - ctx.px(28), ins, t.muted)
            return h
        sx = x + width - pad
        if meta:
            m = ctx.measure(meta, "caption")
            if beside:
                _text_node(ctx, m, sx - ctx.px(TRAILING_DP) - m.width, cy - m.height / 2, t.muted, text=meta)
            else:
                _text_node(ctx, m, sx - m.width, y + ctx.px(14), t.muted, text=meta)
        if badge:
            bx = sx - ctx.px(12)
            draw_badge(ctx, badge, bx, cy + (ctx.px(4) if meta else -ctx.px(8)))
        elif has_trailing:
            icon_button(ctx, item["trailing"], sx - ctx.px(12), cy, ins, t.muted)
    return h


def _leading_width(ctx, item, ins) -> float:
    if item.get("avatar") is not None and _item_text(ctx, item, "avatar", ins):
        return ctx.px(40)
    if item.get("image") is not None and _item_text(ctx, item, "image", ins):
        return ctx.px(56)
    if item.get("icon") is not None and _item_text(ctx, item, "icon", ins):
        return ctx.px(40)
    return 0.0


def _card_item(ctx, widget, ins, x, y, width) -> float:
    t = ctx.theme
    item = widget.props.get("item", {})
    pad = ctx.px(PAD_DP)
    image = _item_text(ctx, item, "image", ins)
    image_h = round(width * 0.5) if image else 0
    title = _item_text(ctx, item, "title", ins)
    subtitle = _item_text(ctx, item, "subtitle", ins)
    meta = _item_text(ctx, item, "meta", ins)
    inner_w = width - 2 * pad
    tm = ctx.measure(title, "subtitle", inner_w, 2)
    sm = ctx.measure(subtitle, "body_small", inner_w, 2) if subtitle else None
    meta_w = inner_w - (ctx.px(48) if item.get("trailing") is not None else 0)
    mm = ctx.measure(meta, "caption", meta_w, 1) if meta else None
    bottom_row = max(mm.height if mm else 0, ctx.px(40) if item.get("trailing") is not None else 0)
    h = image_h + pad + tm.height + (sm.height + ctx.px(4) if sm else 0) + (bottom_row + ctx.px(4)) + pad
    box = Box(x, y, x + width, y + h)
    node = _item_node(ctx, widget, box, ins)
    if not ctx.canvas.visible(box):
        return h
    ctx.canvas.rect(
        box,
        t.surface_variant if not t.dark else t.surface,
        ctx.radius(16),
        outline=t.divider,
        outline_width=max(1, ctx.px(1)),
    )
    with ctx.canvas.parent(node):
        if image:
            ib = Box(x, y, x + width, y + image_h)
            ctx.canvas.image(ib, image, "top_rounded", ctx.radius(16))
            ctx.canvas.node(Node("android.widget.ImageView", "Image", ib))
        ty = y + image_h + pad
        _text_node(ctx, tm, x + pad, ty, t.on_surface, text=title)
        ty += tm.height + ctx.px(4)
        if sm:
            _text_node(ctx, sm, x + pad, ty, t.muted, text=subtitle)
            ty += sm.height + ctx.px(4)
        row_cy = ty + bottom_row / 2
        if mm:
            _text_node(ctx, mm, x + pad, row_cy - mm.height / 2, t.muted, text=meta)
        if item.get("trailing") is not None:
            icon_button(ctx, item["trailing"], x + width - pad - ctx.px(12), row_cy, ins, t.muted)
    return h


# ---------------------------------------------------------------- horizontal lists


def _scroll_offset(ctx, key: str) -> float:
    return ctx.state.scroll_of(key)


def _horizontal_list(ctx, widget, x, y, width, ns):
    t = ctx.theme
    p = widget.props
    item = p.get("item", {})
    rows = items_of(ctx, widget, ns)
    pad, gap = ctx.px(PAD_DP), ctx.px(12)
    avatars = item.get("avatar") is not None
    cell_w = ctx.px(72) if avatars else ctx.px(140)
    pic_h = ctx.px(64) if avatars else ctx.px(96)
    title_m = [ctx.measure(_item_text(ctx, item, "title", r), "caption", cell_w, 1 if avatars else 2) for r in rows]
    h = pic_h + ctx.px(8) + max((m.height for m in title_m), default=0) + ctx.px(8)
    viewport = Box(x, y, x + width, y + h)
    extent = 2 * pad + len(rows) * cell_w + max(0, len(rows) - 1) * gap
    offset = min(max(0.0, _scroll_offset(ctx, widget.key)), max(0.0, extent - width))
    ctx.canvas.scroll_areas.append(ScrollArea(widget.key, viewport, "x", extent, offset))
    node = _list_node(ctx, widget, "androidx.recyclerview.widget.RecyclerView", viewport, scrollable=extent > width)
    with ctx.canvas.clipped(viewport), ctx.canvas.parent(node):
        cx = x + pad - offset
        for ins, m in zip(rows, title_m):
            box = Box(cx, y, cx + cell_w, y + h)
            inode = _item_node(ctx, widget, box, ins)
            if ctx.canvas.visible(box):
                with ctx.canvas.parent(inode):
                    if avatars:
                        s = pic_h
                        pb = Box(cx + (cell_w - s) / 2, y, cx + (cell_w + s) / 2, y + s)
                        ctx.canvas.image(pb, _item_text(ctx, item, "avatar", ins), "circle")
                    else:
                        pb = Box(cx, y, cx + cell_w, y + pic_h)
                        ctx.canvas.image(pb, _item_text(ctx, item, "image", ins), "rounded", ctx.radius(12))
                    ctx.canvas.node(Node("android.widget.ImageView", "Image", pb))
                    if m.lines:
                        _text_node(
                            ctx,
                            m,
                            cx,
                            y + pic_h + ctx.px(6),
                            t.on_surface,
                            cell_w,
                            "center" if avatars else "left",
                            text=_item_text(ctx, item, "title", ins),
                        )
            cx += cell_w + gap
    return h


# ---------------------------------------------------------------- grids


def place_grid(ctx, widget, x, y, width, ns):
    t = ctx.theme
    p = widget.props
    item = p.get("item", {})
    rows = items_of(ctx, widget, ns)
    cols = max(1, p.get("columns", 2))
    pad, gap = ctx.px(PAD_DP), ctx.px(12)
    cell_w = (width - 2 * pad - (cols - 1) * gap) / cols
    node = _list_node(ctx, widget, "android.widget.GridView", Box(x, y, x + width, y + 1))
    top = y
    with ctx.canvas.parent(node):
        if not rows:
            return _empty(ctx, widget, x, y, width, ns, node)
        for start in range(0, len(rows), cols):
            chunk = rows[start : start + cols]
            measured = []
            for ins in chunk:
                tm = ctx.measure(_item_text(ctx, item, "title", ins), "body_small", cell_w - ctx.px(16), 2)
                sm = ctx.measure(_item_text(ctx, item, "subtitle", ins), "label", cell_w - ctx.px(16), 1)
                measured.append((tm, sm))
            image_h = cell_w * 0.9 if item.get("image") is not None else 0
            icon_h = ctx.px(GRID_ICON_BAND_DP) if not image_h and item.get("icon") is not None else 0
            image_h = image_h or icon_h
            text_h = max(tm.height + (sm.height + ctx.px(2) if sm.lines else 0) for tm, sm in measured)
            h = image_h + ctx.px(8) + text_h + ctx.px(12)
            for col, (ins, (tm, sm)) in enumerate(zip(chunk, measured)):
                cx = x + pad + col * (cell_w + gap)
                box = Box(cx, y, cx + cell_w, y + h)
                inode = _item_node(ctx, widget, box, ins, "android.widget.FrameLayout")
                if not ctx.canvas.visible(box):
                    continue
                ctx.canvas.rect(box, t.surface_variant if not t.dark else t.surface, ctx.radius(12))
                with ctx.canvas.parent(inode):
                    if icon_h:
                        name = _item_text(ctx, item, "icon", ins)
                        if name:
                            s = ctx.px(32)
                            ib = Box(cx + ctx.px(8), y + ctx.px(12), cx + ctx.px(8) + s, y + ctx.px(12) + s)
                            ctx.canvas.icon(ib, name, t.primary)
                            ctx.canvas.node(
                                Node("android.widget.ImageView", "Icon", ib, content_desc=spoken_name(name), icon=name)
                            )
                    elif image_h:
                        ib = Box(cx, y, cx + cell_w, y + image_h)
                        ctx.canvas.image(ib, _item_text(ctx, item, "image", ins), "top_rounded", ctx.radius(12))
                        ctx.canvas.node(Node("android.widget.ImageView", "Image", ib))
                    ty = y + image_h + ctx.px(8)
                    if tm.lines:
                        _text_node(ctx, tm, cx + ctx.px(8), ty, t.on_surface, text=_item_text(ctx, item, "title", ins))
                        ty += tm.height + ctx.px(2)
                    if sm.lines:
                        _text_node(ctx, sm, cx + ctx.px(8), ty, t.primary, text=_item_text(ctx, item, "subtitle", ins))
                    badge = _badge_text(ctx, item, ins)
                    if badge:
                        draw_badge(ctx, badge, cx + ctx.px(20), y + ctx.px(8))
                    if item.get("trailing") is not None:
                        r = ctx.px(18)
                        bx, by = cx + cell_w - ctx.px(26), y + ctx.px(26)
                        ctx.canvas.rect(Box(bx - r, by - r, bx + r, by + r), t.surface, r)
                        icon_button(ctx, item["trailing"], bx, by, ins, t.on_surface, 20)
            y += h + gap
        y -= gap
    node.bounds = Box(x, top, x + width, y)
    return y - top


# ---------------------------------------------------------------- chips


def place_chips(ctx, widget, x, y, width, ns):
    t = ctx.theme
    p = widget.props
    pad, gap = ctx.px(PAD_DP), ctx.px(8)
    h = ctx.px(32)
    cx, cy, top = x + pad, y, y
    current = ns.get(p["var"]) if p.get("var") else None
    for chip in p["items"]:
        label = ctx.text_of(chip["label"], ns)
        value = chip["value"]
        selected = p.get("var") is not None and current == value
        m = ctx.measure(label, "label")
        w = m.width + ctx.px(32) + (ctx.px(26) if selected else 0)
        if cx + w > x + width - pad and cx > x + pad:
            cx, cy = x + pad, cy + h + gap
        box = Box(cx, cy, cx + w, cy + h)
        if selected:
            ctx.canvas.rect(box, t.primary_container, ctx.radius(8))
            s = ctx.px(18)
            ctx.canvas.icon(
                Box(cx + ctx.px(8), cy + (h - s) / 2, cx + ctx.px(8) + s, cy + (h + s) / 2),
                "check",
                t.on_primary_container,
            )
            tx = cx + ctx.px(34)
        else:
            ctx.canvas.rect(box, t.background, ctx.radius(8), outline=t.outline, outline_width=max(1, ctx.px(1)))
            tx = cx + ctx.px(16)
        ctx.draw_text(m, tx, cy + (h - m.height) / 2, t.on_primary_container if selected else t.on_surface)
        extra = handler(ctx, p.get("on_tap"), {"value": value})

        def tap(value=value, extra=extra):
            if p.get("var"):
                ctx.ctl.set_var(p["var"], value)
            if extra:
                extra()

        node = Node(
            "com.google.android.material.chip.Chip",
            "TextButton",
            box,
            text=label,
            checkable=True,
            checked=selected,
            selected=selected,
            clickable=True,
            on_tap=tap,
            hit=Box(box.x0, box.y0 - ctx.px(8), box.x1, box.y1 + ctx.px(8)),
        )
        ctx.canvas.node(node)
        ctx.canvas.target(node.hit, tap, None, node)
        cx += w + gap
    return cy + h - top


# ---------------------------------------------------------------- carousels


def _pages(ctx, widget, ns) -> list[dict]:
    p = widget.props
    if p.get("pages") is not None:
        return [
            {
                **ns,
                "item": {"image": ctx.text_of(page["image"], ns), "title": ctx.text_of(page.get("title"), ns)},
                "index": i,
            }
            for i, page in enumerate(p["pages"])
        ]
    item = p.get("item", {})
    out = []
    for ins in items_of(ctx, widget, ns):
        record = dict(ins["item"]) if isinstance(ins["item"], dict) else {"value": ins["item"]}
        record.setdefault("image", "")
        out.append(
            {
                **ins,
                "shown_image": ctx.text_of(item.get("image"), ins) or record.get("image", ""),
                "shown_title": ctx.text_of(item.get("title"), ins) or record.get("title", ""),
            }
        )
    return out


def place_carousel(ctx, widget, x, y, width, ns):
    p = widget.props
    pages = _pages(ctx, widget, ns)
    if not pages:
        return 0.0
    pad = ctx.px(PAD_DP)
    h = ctx.px(p.get("height", 180))
    var = p.get("var")
    current = int(ns.get(var) or 0) if var else ctx.state.pages.get(widget.key, 0)
    current = min(max(current, 0), len(pages) - 1)
    ins = pages[current]
    image = ins.get("shown_image", ins["item"].get("image", ""))
    title = ins.get("shown_title", ins["item"].get("title", ""))
    box = Box(x + pad, y, x + width - pad, y + h)
    ctx.canvas.scroll_areas.append(
        ScrollArea(widget.key, box, "x", width * len(pages), current * width, "carousel", len(pages), var)
    )
    ctx.canvas.image(box, image, "rounded", ctx.radius(16))
    context = {"item": ins["item"], "index": current}
    node = make_node(ctx, widget, "android.widget.ImageView", "Image", box, ns, context=context, desc=title)
    if not node.content_desc:
        node.content_desc = title
    if title:
        m = ctx.measure(title, "subtitle", box.width - 2 * pad, 2)
        band = Box(box.x0, box.y1 - m.height - 2 * pad, box.x1, box.y1)
        ctx.canvas.add(Rect(band, (0, 0, 0), ctx.radius(16), alpha=0.45, corners=(False, False, True, True)))
        tb = ctx.draw_text(m, box.x0 + pad, band.y0 + pad, (255, 255, 255))
        ctx.canvas.node(Node("android.widget.TextView", "Text", tb, text=title))
    dots = page_dots(ctx, None, x, y + h + ctx.px(8), width, len(pages), current, ns)
    return h + ctx.px(8) + dots
