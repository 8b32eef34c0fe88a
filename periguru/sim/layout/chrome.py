"""The frame around an app's body: status bar, toolbar, tabs, bottom navigation, FAB, and the
system navigation bar (Back, Home, Recents)."""

from __future__ import annotations

from ...geometry import Box
from ..render.canvas import ScrollArea
from ..runtime.node import Node
from ..spec.model import Effect
from .context import LayoutContext
from .widgets import draw_badge, handler, icon_button

STATUS_DP, TOOLBAR_DP, LARGE_TOOLBAR_DP, TABS_DP, BOTTOM_NAV_DP, NAV_BAR_DP = 24, 64, 112, 48, 80, 48
LARGE_SUBTITLE_DP = 24  # a large toolbar grows by this with a subtitle under its headline
SYSTEM_UI = "com.android.systemui"
BATTERY_ICONS = ("battery_3_bar", "battery_4_bar", "battery_5_bar", "battery_6_bar", "battery_full")


def status_bar(ctx: LayoutContext, transparent: bool = False) -> float:
    t = ctx.theme
    h = ctx.px(STATUS_DP)
    box = Box(0, 0, ctx.width, h)
    if not transparent:
        ctx.canvas.rect(box, t.status_bar)
    color = t.on_surface if not transparent else (255, 255, 255)
    node = ctx.canvas.node(Node("android.widget.FrameLayout", "", box, resource_id=f"{SYSTEM_UI}:id/status_bar"))
    hour, minute = 7 + ctx.seed % 14, (ctx.seed * 17 + 9) % 60
    battery = 35 + (ctx.seed * 29) % 66
    with ctx.canvas.parent(node):
        m = ctx.measure(f"{hour}:{minute:02d}", "label")
        tb = ctx.draw_text(m, ctx.px(20), (h - m.height) / 2, color)
        ctx.canvas.node(
            Node("android.widget.TextView", "", tb, text=" ".join(m.lines), resource_id=f"{SYSTEM_UI}:id/clock")
        )
        s = ctx.px(16)
        x = ctx.width - ctx.px(20)
        pm = ctx.measure(f"{battery}%", "caption")
        x -= pm.width
        ctx.draw_text(pm, x, (h - pm.height) / 2, color)
        names = (BATTERY_ICONS[min(4, (battery - 30) // 15)], "signal_cellular_4_bar", "wifi")
        for name, desc in zip(names, (f"Battery {battery} percent", "Phone signal full", "Wifi signal full")):
            x -= s + ctx.px(4)
            ib = Box(x, (h - s) / 2, x + s, (h + s) / 2)
            ctx.canvas.icon(ib, name, color)
            ctx.canvas.node(Node("android.widget.ImageView", "", ib, content_desc=desc))
        if ctx.seed % 3 == 0:
            ib = Box(tb.x1 + ctx.px(8), (h - s) / 2, tb.x1 + ctx.px(8) + s, (h + s) / 2)
            ctx.canvas.icon(ib, "notifications", color)
            ctx.canvas.node(Node("android.widget.ImageView", "", ib, content_desc="Notification"))
    return h


def toolbar(ctx: LayoutContext, spec: dict | None, y: float, transparent: bool = False) -> float:
    if spec is None:
        return 0.0
    t = ctx.theme
    style = spec.get("style", "small")
    subtitle = ctx.text_of(spec.get("subtitle"))
    h = ctx.px(TOOLBAR_DP)
    if style == "large":
        h = ctx.px(LARGE_TOOLBAR_DP + (LARGE_SUBTITLE_DP if subtitle else 0))
    box = Box(0, y, ctx.width, y + h)
    if not transparent:
        ctx.canvas.rect(box, t.background)
    ctx.canvas.blocker(box)
    fg = t.on_surface if not transparent else (255, 255, 255)
    node = ctx.canvas.node(
        Node("androidx.appcompat.widget.Toolbar", "UpperTaskBar", box, resource_id=ctx.resource_id("toolbar"))
    )
    row_cy = y + ctx.px(TOOLBAR_DP) / 2
    with ctx.canvas.parent(node):
        left = ctx.px(16)
        nav = spec.get("nav", "none")
        if nav not in ("none", None):
            if nav == "back":
                nav_spec = {"icon": _const("arrow_back"), "desc": _const("Navigate up")}
                tap = lambda: ctx.ctl.run([Effect("back")])
            elif nav == "menu":
                nav_spec = {"icon": _const("menu"), "desc": _const("Open navigation drawer")}
                tap = lambda: ctx.ctl.run([Effect("drawer", "open")])
            else:
                nav_spec, tap = nav, None
            icon_button(ctx, nav_spec, ctx.px(28), row_cy, ctx.ns, fg, resource="nav_button", on_tap=tap)
            left = ctx.px(72)
        actions = [a for a in spec.get("actions", []) if a.get("visible") is None or ctx.truth(a["visible"])]
        right = ctx.width - ctx.px(4)
        centres = []
        for _ in actions:
            centres.append(right - ctx.px(24))
            right -= ctx.px(48)
        for action, cx in zip(reversed(actions), reversed(centres)):
            icon_button(ctx, action, cx, row_cy, ctx.ns, fg)
        title = ctx.text_of(spec.get("title"))
        if title:
            if style == "large":
                width = ctx.width - ctx.px(32)
                m = ctx.measure(title, "headline", width, 1)
                sm = ctx.measure(subtitle, "body_small", width, 1) if subtitle else None
                ty = y + h - ctx.px(20) - m.height - (sm.height if sm else 0)
                tb = ctx.draw_text(m, ctx.px(16), ty, fg)
            else:
                width = right - left - ctx.px(8)
                m = ctx.measure(title, "toolbar", width, 1)
                sm = ctx.measure(subtitle, "caption", width, 1) if subtitle else None
                block = m.height + (sm.height if sm else 0)
                ty = row_cy - block / 2
                if style == "center":
                    tb = ctx.draw_text(m, 0, ty, fg, ctx.width, "center")
                else:
                    tb = ctx.draw_text(m, left, ty, fg)
            ctx.canvas.node(
                Node("android.widget.TextView", "Text", tb, text=title, resource_id=ctx.resource_id("toolbar_title"))
            )
            if sm:
                color = t.muted if not transparent else fg
                if style == "center":
                    sb = ctx.draw_text(sm, 0, ty + m.height, color, ctx.width, "center")
                else:
                    sb = ctx.draw_text(sm, tb.x0, ty + m.height, color)
                ctx.canvas.node(
                    Node(
                        "android.widget.TextView",
                        "Text",
                        sb,
                        text=subtitle,
                        resource_id=ctx.resource_id("toolbar_subtitle"),
                    )
                )
    return h


def _const(value):
    """A fixed value where the spec expects an expression or template."""
    from ..spec.model import Const

    return Const(value)


def tabs(ctx: LayoutContext, spec: dict | None, y: float) -> float:
    if spec is None:
        return 0.0
    t = ctx.theme
    h = ctx.px(TABS_DP)
    box = Box(0, y, ctx.width, y + h)
    ctx.canvas.rect(box, t.background)
    ctx.canvas.blocker(box)
    ctx.canvas.rect(Box(0, box.y1 - max(1, ctx.px(1)), ctx.width, box.y1), t.divider)
    current = ctx.ns.get(spec["var"])
    labels = [ctx.text_of(item["label"]) for item in spec["items"]]
    measured = [ctx.measure(label, "label") for label in labels]
    natural = [m.width + ctx.px(32) for m in measured]
    fixed = sum(natural) <= ctx.width and len(labels) <= 5
    widths = [ctx.width / len(labels)] * len(labels) if fixed else natural
    key = "tabs"
    extent = sum(widths)
    offset = 0.0 if fixed else min(max(0.0, ctx.state.scroll_of(key)), max(0.0, extent - ctx.width))
    if not fixed:
        ctx.canvas.scroll_areas.append(ScrollArea(key, box, "x", extent, offset))
    node = ctx.canvas.node(
        Node("android.widget.HorizontalScrollView", "", box, scrollable=not fixed, resource_id=ctx.resource_id("tabs"))
    )
    x = -offset
    with ctx.canvas.clipped(box), ctx.canvas.parent(node):
        for item, m, w in zip(spec["items"], measured, widths):
            selected = current == item["value"]
            tb = ctx.draw_text(m, x, y + (h - m.height) / 2, t.primary if selected else t.muted, w, "center")
            cell = Box(x, y, x + w, y + h)
            if selected:
                ctx.canvas.rect(
                    Box(tb.x0 - ctx.px(2), box.y1 - ctx.px(3), tb.x1 + ctx.px(2), box.y1), t.primary, ctx.px(1.5)
                )
            effects = (
                [Effect("set", {spec["var"]: _const(item["value"])})]
                + (item.get("on_tap") or [])
                + (spec.get("on_tap") or [])
            )
            tap = handler(ctx, effects)
            tab = Node(
                "android.widget.TextView",
                "TextButton",
                cell,
                text=" ".join(m.lines),
                selected=selected,
                clickable=True,
                on_tap=tap,
            )
            ctx.canvas.node(tab)
            ctx.canvas.target(cell, tap, None, tab)
            x += w
    return h


def bottom_nav(ctx: LayoutContext, spec: dict | None, bottom: float) -> float:
    if spec is None:
        return 0.0
    t = ctx.theme
    h = ctx.px(BOTTOM_NAV_DP)
    box = Box(0, bottom - h, ctx.width, bottom)
    ctx.canvas.rect(box, t.surface_variant)
    ctx.canvas.blocker(box)
    node = ctx.canvas.node(
        Node(
            "com.google.android.material.bottomnavigation.BottomNavigationView",
            "",
            box,
            resource_id=ctx.resource_id("bottom_navigation"),
        )
    )
    items = spec["items"]
    w = ctx.width / len(items)
    current_var = ctx.ns.get(spec["var"]) if spec.get("var") else None
    with ctx.canvas.parent(node):
        for i, item in enumerate(items):
            if item.get("screen"):
                selected = ctx.state.screen == item["screen"]
            else:
                selected = spec.get("var") is not None and item.get("value") == current_var
            cell = Box(i * w, box.y0, (i + 1) * w, box.y1)
            effects = []
            if item.get("screen"):
                effects.append(Effect("switch", item["screen"]))
            if spec.get("var") and "value" in item:
                effects.append(Effect("set", {spec["var"]: _const(item["value"])}))
            effects += item.get("on_tap") or []
            tap = handler(ctx, effects)
            label = ctx.text_of(item["label"])
            cell_node = ctx.canvas.node(
                Node(
                    "android.widget.FrameLayout",
                    "",
                    cell,
                    clickable=tap is not None,
                    selected=selected,
                    content_desc=label,
                    on_tap=tap,
                )
            )
            if tap:
                ctx.canvas.target(cell, tap, None, cell_node)
            cx = cell.center.x
            iy = box.y0 + ctx.px(12)
            with ctx.canvas.parent(cell_node):
                if selected:
                    ctx.canvas.rect(
                        Box(cx - ctx.px(32), iy, cx + ctx.px(32), iy + ctx.px(32)), t.primary_container, ctx.px(16)
                    )
                s = ctx.px(24)
                ib = Box(cx - s / 2, iy + ctx.px(4), cx + s / 2, iy + ctx.px(4) + s)
                name = ctx.text_of(item["icon"])
                ctx.canvas.icon(ib, name, t.on_primary_container if selected else t.muted)
                ctx.canvas.node(Node("android.widget.ImageView", "Icon", ib, content_desc=label, icon=name))
                badge = ctx.text_of(item.get("badge")) if item.get("badge") is not None else ""
                if badge and badge not in ("0", "None", "False"):
                    draw_badge(ctx, badge, ib.x1, ib.y0 - ctx.px(4))
                m = ctx.measure(label, "nav_label", w - ctx.px(4), 1)
                tb = ctx.draw_text(m, cell.x0, iy + ctx.px(36), t.on_surface if selected else t.muted, w, "center")
                ctx.canvas.node(Node("android.widget.TextView", "Text", tb, text=label))
    return h


def fab(ctx: LayoutContext, spec: dict | None, bottom: float) -> None:
    if spec is None:
        return
    t = ctx.theme
    label = ctx.text_of(spec.get("label")) if spec.get("label") is not None else ""
    icon = ctx.text_of(spec["icon"])
    s = ctx.px(56)
    m = ctx.measure(label, "label") if label else None
    w = s if m is None else m.width + ctx.px(24 + 24 + 12 + 20)
    x1, y1 = ctx.width - ctx.px(16), bottom - ctx.px(16)
    box = Box(x1 - w, y1 - s, x1, y1)
    ctx.canvas.rect(Box(box.x0, box.y0 + ctx.px(3), box.x1, box.y1 + ctx.px(3)), (0, 0, 0), ctx.radius(16), alpha=0.18)
    ctx.canvas.rect(box, t.primary_container, ctx.radius(16))
    g = ctx.px(24)
    gx = box.x0 + (ctx.px(16) if m else (s - g) / 2)
    ctx.canvas.icon(Box(gx, box.center.y - g / 2, gx + g, box.center.y + g / 2), icon, t.on_primary_container)
    if m:
        ctx.draw_text(m, gx + g + ctx.px(12), box.center.y - m.height / 2, t.on_primary_container)
    tap = handler(ctx, spec.get("on_tap"))
    desc = ctx.text_of(spec.get("desc")) if spec.get("desc") is not None else (label or icon.replace("_", " "))
    node = Node(
        "android.widget.Button" if m else "android.widget.ImageButton",
        "TextButton" if m else "Icon",
        box,
        text=label,
        content_desc=desc,
        clickable=tap is not None,
        on_tap=tap,
        resource_id=ctx.resource_id("fab"),
        icon=icon,
    )
    ctx.canvas.node(node)
    if tap:
        ctx.canvas.target(box, tap, None, node)


def nav_bar(ctx: LayoutContext) -> float:
    t = ctx.theme
    h = ctx.px(NAV_BAR_DP)
    box = Box(0, ctx.height - h, ctx.width, ctx.height)
    ctx.canvas.rect(box, t.nav_bar)
    ctx.canvas.blocker(box)
    node = ctx.canvas.node(
        Node("android.widget.FrameLayout", "", box, resource_id=f"{SYSTEM_UI}:id/navigation_bar_frame")
    )
    color = t.muted
    s = ctx.px(9)
    line = max(2.0, ctx.px(1.6))
    with ctx.canvas.parent(node):
        for name, fx in (("back", 0.25), ("home", 0.5), ("recents", 0.75)):
            cx, cy = ctx.width * fx, box.center.y
            if name == "back":
                points = ((cx + s * 0.8, cy - s), (cx - s * 0.9, cy), (cx + s * 0.8, cy + s))
                ctx.canvas.shape("polygon", points, color, line)
            elif name == "home":
                ctx.canvas.shape("ellipse", ((cx - s, cy - s), (cx + s, cy + s)), color, line)
            else:
                ctx.canvas.shape(
                    "rectangle", ((cx - s * 0.85, cy - s * 0.85), (cx + s * 0.85, cy + s * 0.85)), color, line
                )
            cell = Box(cx - ctx.px(36), box.y0, cx + ctx.px(36), box.y1)
            tap = lambda n=name: ctx.ctl.system(n)
            desc = {"back": "Back", "home": "Home", "recents": "Overview"}[name]
            button = ctx.canvas.node(
                Node(
                    "android.widget.ImageView",
                    "",
                    Box(cx - s - ctx.px(4), cy - s - ctx.px(4), cx + s + ctx.px(4), cy + s + ctx.px(4)),
                    content_desc=desc,
                    resource_id=f"{SYSTEM_UI}:id/{name}",
                    clickable=True,
                    on_tap=tap,
                    hit=cell,
                )
            )
            ctx.canvas.target(cell, tap, None, button)
    return h
