"""One whole screen: chrome, the scrolled body and the overlays, as a `Layout` the painter draws
and the phone hit-tests."""

from __future__ import annotations

from dataclasses import dataclass

from ...geometry import Box
from ..render.canvas import Canvas, ScrollArea, Target, finish_nodes
from ..render.themes import Theme
from ..runtime.keyboard import keyboard_height
from ..runtime.node import Node
from ..runtime.state import PhoneState
from ..spec.model import AppSpec
from . import chrome, overlays
from .context import LayoutContext
from .widgets import BODY_GAP_DP, BODY_PAD_DP, place_stack

BODY_KEY = "body"


@dataclass
class Layout:
    ops: list
    roots: list[Node]
    targets: list[Target]
    scroll_areas: list[ScrollArea]
    body: Box
    keyboard: Box | None = None


def layout_screen(
    app: AppSpec, theme: Theme, size: tuple[int, int], seed: int, state: PhoneState, controller
) -> Layout:
    width, height = size
    canvas = Canvas(width, height)
    ctx = LayoutContext(app, theme, width, height, seed, canvas, state, controller, state.namespace())
    screen = app.screens[state.screen]
    canvas.rect(Box(0, 0, width, height), theme.background)
    background = ctx.text_of(screen.get("background")) if screen.get("background") is not None else ""
    if background:
        canvas.image(Box(0, 0, width, height), background)
    top = chrome.status_bar(ctx, transparent=bool(background))
    top += chrome.toolbar(ctx, screen.get("toolbar"), top, transparent=bool(background))
    top += chrome.tabs(ctx, screen.get("tabs"), top)
    nav_top = height - round(ctx.px(chrome.NAV_BAR_DP))
    keyboard_top = nav_top - keyboard_height(ctx.dp) if state.keyboard.visible else None
    bottom_nav_h = 0 if keyboard_top is not None or screen.get("bottom_nav") is None else ctx.px(chrome.BOTTOM_NAV_DP)
    body_bottom = keyboard_top if keyboard_top is not None else nav_top - bottom_nav_h
    viewport = Box(0, top, width, max(top + 1, body_bottom))
    _body(ctx, screen, viewport)
    if bottom_nav_h:
        chrome.bottom_nav(ctx, screen.get("bottom_nav"), nav_top)
    if keyboard_top is None:
        chrome.fab(ctx, screen.get("fab"), nav_top - bottom_nav_h)
    if state.drawer and screen.get("drawer") is not None:
        overlays.drawer(ctx, screen.get("drawer"), chrome.STATUS_DP * ctx.dp, nav_top)
    if state.modal is not None:
        name, context = state.modal
        spec = app.modal(name, state.screen)
        if spec is not None:
            overlays.modal(ctx, name, spec, context, ctx.px(chrome.STATUS_DP), keyboard_top or nav_top)
    keyboard_box = overlays.keyboard(ctx, nav_top) if keyboard_top is not None else None
    if state.toast:
        overlays.toast(ctx, state.toast, keyboard_top or (nav_top - bottom_nav_h))
    chrome.nav_bar(ctx)
    roots = finish_nodes(canvas.roots, width, height)
    return Layout(canvas.ops, roots, canvas.targets, canvas.scroll_areas, viewport, keyboard_box)


def _body(ctx: LayoutContext, screen, viewport: Box) -> None:
    canvas = ctx.canvas
    offset = max(0.0, ctx.state.scroll_of(BODY_KEY))
    bottom_pad = ctx.px(88 if screen.get("fab") is not None else 16)
    node = Node("android.widget.ScrollView", "", viewport, key=f"{screen.name}/body")
    canvas.node(node)
    start_ops, start_targets, start_areas = len(canvas.ops), len(canvas.targets), len(canvas.scroll_areas)
    for attempt in range(2):
        with canvas.clipped(viewport), canvas.parent(node):
            content = place_stack(
                ctx,
                screen.body,
                0,
                viewport.y0 + ctx.px(BODY_GAP_DP) - offset,
                ctx.width,
                ctx.ns,
                BODY_GAP_DP,
                BODY_PAD_DP,
            )
        extent = content + ctx.px(BODY_GAP_DP) + bottom_pad
        max_offset = max(0.0, extent - viewport.height)
        if offset <= max_offset + 0.5 or attempt == 1:
            break
        # The content got shorter than the scroll position (a filter, a deletion): clamp and redo.
        offset = max_offset
        del canvas.ops[start_ops:]
        del canvas.targets[start_targets:]
        del canvas.scroll_areas[start_areas:]
        node.children.clear()
    ctx.state.set_scroll(BODY_KEY, offset)
    node.scrollable = max_offset > 0
    canvas.scroll_areas.insert(start_areas, ScrollArea(BODY_KEY, viewport, "y", extent, offset))
