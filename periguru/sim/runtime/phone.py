"""The simulated phone: an app spec brought to life. It only takes touches (and the Back button),
shows pixels, and exposes ground truth (hierarchy, state) for evaluation and training.

    phone = Phone("news", theme="dark", size=(1080, 2340), seed=3)
    image = phone.screenshot()
    phone.tap(540, 900); phone.swipe(540, 1800, 540, 900); phone.back()
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from functools import lru_cache

import numpy as np

from ...errors import PeriguruError
from ...geometry import Box
from ..errors import SpecError
from ..layout.chrome import NAV_BAR_DP
from ..layout.screen import BODY_KEY, Layout, layout_screen
from ..render.painter import Painter
from ..render.themes import parse_theme
from ..spec.apps import get_app
from ..spec.model import AppSpec
from .effects import run_effects
from .gestures import (
    LONG_PRESS_S,
    PAGE_DRAG_DP,
    TAP_SLOP_DP,
    TouchEvent,
    classify,
    fling_distance,
    long_press_events,
    swipe_events,
    tap_events,
)
from .keyboard import Key, keyboard_height, keyboard_keys
from .node import Node, walk_all
from .state import Focus, PhoneState

MIN_SIDE, MAX_SIDE = 240, 4096


@lru_cache(maxsize=8)
def _painter(seed: int) -> Painter:
    """Painters (and their caches of glyphs and pictures) are shared by phones with the same seed."""
    return Painter(seed)


def _check_size(size) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in size)
    except (TypeError, ValueError):
        raise PeriguruError(f"a phone size is (width, height) in pixels, e.g. (1080, 2340), not {size!r}") from None
    if not (MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE):
        raise PeriguruError(f"a phone size must be between {MIN_SIDE} and {MAX_SIDE} px a side, not {width}x{height}")
    if width > height:
        raise PeriguruError(f"the phone is held upright: width {width} must not exceed height {height}")
    return width, height


def _check_start(app: AppSpec, start):
    if start is None:
        return None
    screens = [start] if isinstance(start, str) else start
    if not isinstance(screens, (list, tuple)) or not screens:
        raise PeriguruError(f"start is a screen name or a non-empty list of screen names, not {start!r}")
    for screen in screens:
        if screen not in app.screens:
            raise PeriguruError(f"app {app.id!r} has no screen {screen!r}; screens: {', '.join(app.screens)}")
    return list(screens)


class _Track:
    """One finger from down to up."""

    def __init__(self, x: float, y: float, t: float):
        self.points = [(x, y, t)]
        self.mode: str | None = None  # None until it moves past the slop: scroll | page | edge | none
        self.area = None
        self.start_offset = 0.0


class Phone:
    def __init__(
        self, app, theme: str = "light", size=(1080, 2340), seed: int = 0, state: dict | None = None, start=None
    ):
        """`start`: the first screen, or the whole back stack as a list of screen names (bottom first,
        e.g. ["home", "article"]); default the app's start screen."""
        self.app: AppSpec = get_app(app)
        self.theme_name = theme
        self.theme = parse_theme(theme, self.app.color)
        self.size = _check_size(size)
        self.width, self.height = self.size
        self.seed = int(seed)
        start = _check_start(self.app, start)
        unknown = [k for k in (state or {}) if k not in self.app.state]
        if unknown:
            raise PeriguruError(
                f"app {self.app.id!r} has no state variable {unknown[0]!r}; "
                f"variables: {', '.join(self.app.state) or 'none'}"
            )
        self._state = PhoneState(self.app, state, start)
        self._layout: Layout | None = None
        self._frame: np.ndarray | None = None
        self._track: _Track | None = None
        self.version = 0
        self.dp = self.width / 411.43 * self.theme.density
        self.log: list[str] = []
        self.last_hit: str | None = None  # what the last tap or long press triggered, None if nothing

    # ------------------------------------------------------------------ what can be observed
    @property
    def state(self) -> dict:
        """The app variables plus screen, stack, modal, drawer, keyboard, focus, toast, taps."""
        return self._state.snapshot()

    @property
    def screen_name(self) -> str:
        return self._state.screen

    @property
    def keyboard_visible(self) -> bool:
        return self._state.keyboard.visible

    @property
    def keyboard_page(self) -> str:
        return self._state.keyboard.page

    @property
    def keyboard_shift(self) -> bool:
        return self._state.keyboard.shift

    def layout(self) -> Layout:
        if self._layout is None:
            try:
                self._layout = layout_screen(self.app, self.theme, self.size, self.seed, self._state, self)
            except SpecError as exc:
                raise SpecError(f"{exc.reason} [drawing screen {self.screen_name!r}]", exc.file, exc.line) from None
            except PeriguruError as exc:
                screen = self.app.screens[self.screen_name]
                raise SpecError(
                    f"cannot draw screen {self.screen_name!r}: {exc}", screen.file or self.app.file, screen.line
                ) from None
        return self._layout

    def screenshot(self) -> np.ndarray:
        """The screen as RGB uint8 (H x W x 3); a fresh copy each call."""
        if self._frame is None:
            layout = self.layout()
            self._frame = _painter(self.seed).paint(layout.ops, self.width, self.height)
        return self._frame.copy()

    def render(self) -> np.ndarray:
        """Lay out and paint the current screen from scratch (caches of glyphs and pictures kept)."""
        self._layout, self._frame = None, None
        return self.screenshot()

    def hierarchy(self) -> list[Node]:
        """The ground truth (UIAutomator-like). For evaluation and training only."""
        return self.layout().roots

    def nodes(self) -> list[Node]:
        return list(walk_all(self.hierarchy()))

    def keyboard_keys(self) -> list[Key]:
        """The keys of the soft keyboard on screen now (empty when it is hidden)."""
        if not self.keyboard_visible:
            return []
        top = self.height - round(NAV_BAR_DP * self.dp) - keyboard_height(self.dp)
        return keyboard_keys(self.width, top, self.dp, self._state.keyboard.page, self._state.keyboard.shift)

    @property
    def nav_bar_box(self) -> Box:
        return Box(0, self.height - round(NAV_BAR_DP * self.dp), self.width, self.height)

    # ------------------------------------------------------------------ touches
    def touch(self, events: Iterable[TouchEvent]) -> None:
        for event in events:
            if not isinstance(event, TouchEvent):
                raise PeriguruError(f"the phone takes TouchEvent(kind, x, y, t), not {event!r}")
            if not (math.isfinite(event.x) and math.isfinite(event.y)):
                raise PeriguruError(f"a touch must be at a finite position, not ({event.x}, {event.y})")
            x = min(max(event.x, 0.0), self.width - 1.0)
            y = min(max(event.y, 0.0), self.height - 1.0)
            getattr(self, f"_on_{event.kind}")(x, y, event.t)

    def tap(self, x: float, y: float) -> None:
        self.touch(tap_events(x, y))

    def long_press(self, x: float, y: float, hold: float = 0.8) -> None:
        self.touch(long_press_events(x, y, hold=max(hold, LONG_PRESS_S)))

    def swipe(self, x0: float, y0: float, x1: float, y1: float, duration: float = 0.3) -> None:
        """A drag that rests before lifting: the content moves by exactly the distance dragged."""
        self.touch(swipe_events(x0, y0, x1, y1, duration))

    def fling(self, x0: float, y0: float, x1: float, y1: float, duration: float = 0.12) -> None:
        self.touch(swipe_events(x0, y0, x1, y1, duration, settle=False))

    def back(self) -> None:
        """The system Back button."""
        self._log("back")
        self.system("back")

    def home(self) -> None:
        self.system("home")

    def _on_down(self, x, y, t):
        self._track = _Track(x, y, t)
        if self._state.toast:
            self._state.toast = None
            self._changed()

    def _on_move(self, x, y, t):
        track = self._track
        if track is None:
            return
        track.points.append((x, y, t))
        x0, y0, _ = track.points[0]
        if track.mode is None and math.hypot(x - x0, y - y0) > TAP_SLOP_DP * self.dp:
            self._start_drag(track, x - x0, y - y0)
        if track.mode == "scroll":
            area = track.area
            delta = (y - y0) if area.axis == "y" else (x - x0)
            self._scroll_to(area, track.start_offset - delta)

    def _on_up(self, x, y, t):
        track = self._track
        self._track = None
        if track is None:
            return
        track.points.append((x, y, t))
        if track.mode is None:
            x0, y0, _ = track.points[0]
            moved = max(math.hypot(px - x0, py - y0) for px, py, _ in track.points)
            if moved > TAP_SLOP_DP * self.dp:
                self._start_drag(track, x - x0, y - y0)
        gesture = classify(track.points, self.dp, self.width)
        if gesture.kind in ("tap", "long_press"):
            self._press(gesture.x0, gesture.y0, gesture.kind == "long_press")
        elif gesture.kind == "back" and track.mode == "edge":
            self._log("back gesture")
            self.system("back")
        elif track.mode == "scroll" and gesture.kind == "fling":
            area = track.area
            velocity = gesture.vy if area.axis == "y" else gesture.vx
            self._scroll_to(area, self._offset(area) - fling_distance(velocity, self.dp))
        elif track.mode == "page":
            dx = gesture.x1 - gesture.x0
            if abs(dx) >= PAGE_DRAG_DP * self.dp or gesture.kind == "fling":
                area = track.area
                current = round(area.offset / max(1.0, area.extent / max(1, area.pages)))
                page = min(max(current + (1 if dx < 0 else -1), 0), area.pages - 1)
                self._log(f"page {page}")
                self.set_page(area.key, area.var, page)

    def _start_drag(self, track: _Track, dx: float, dy: float) -> None:
        x0, y0, _ = track.points[0]
        edge = 12.0 * self.dp
        if (x0 <= edge or x0 >= self.width - edge) and abs(dx) > abs(dy):
            track.mode = "edge"
            return
        axis = "x" if abs(dx) > abs(dy) else "y"
        for area in reversed(self.layout().scroll_areas):
            v = area.viewport
            if area.axis != axis or not (v.x0 <= x0 <= v.x1 and v.y0 <= y0 <= v.y1):
                continue
            if area.kind == "carousel":
                track.mode, track.area = "page", area
                return
            if area.max_offset > 0:
                track.mode, track.area = "scroll", area
                track.start_offset = self._offset(area)
                return
        track.mode = "none"

    def _offset(self, area) -> float:
        return self._state.scroll_of(area.key)

    def _scroll_to(self, area, offset: float) -> None:
        offset = min(max(0.0, offset), area.max_offset)
        if abs(offset - self._state.scroll_of(area.key)) >= 0.5:
            self._state.set_scroll(area.key, offset)
            self._changed()

    def _press(self, x: float, y: float, long: bool) -> None:
        self.last_hit = None
        layout = self.layout()
        for target in reversed(layout.targets):
            box = target.box
            if not (box.x0 <= x <= box.x1 and box.y0 <= y <= box.y1):
                continue
            function = target.on_long_press if long else target.on_tap
            what = target.node.describe() if target.node is not None else "background"
            if function is None:
                self._log(f"{'long press' if long else 'tap'} ({x:.0f}, {y:.0f}) on {what}: nothing")
                return
            self._log(f"{'long press' if long else 'tap'} ({x:.0f}, {y:.0f}) on {what}")
            if target.node is not None and target.node.interactive:
                self._state.taps += 1
            self.last_hit = what
            function()
            self._changed()
            return
        self._log(f"{'long press' if long else 'tap'} ({x:.0f}, {y:.0f}): nothing there")

    def _changed(self) -> None:
        self.version += 1
        self._layout, self._frame = None, None

    def _log(self, message: str) -> None:
        self.log.append(message)
        del self.log[:-200]

    # ------------------------------------------------------------------ the controller layout handlers call
    def run(self, effects, context: dict | None = None) -> None:
        run_effects(self._state, effects, context)
        self._changed()

    def focus(self, field_key: str, info: dict) -> None:
        before = next((n for n in walk_all(self.layout().roots) if n.key == field_key), None)
        in_body = before is not None and self._state.modal is None
        self._state.focus_info = Focus(
            field_key,
            info["var"],
            info.get("id", ""),
            info.get("on_submit") or [],
            info.get("multiline", False),
            info.get("context") or {},
        )
        if not self._state.keyboard.visible:
            self._state.keyboard.visible = True
            self._state.keyboard.page, self._state.keyboard.shift = "letters", False
        self._changed()
        if in_body:
            keyboard_top = self.height - round(NAV_BAR_DP * self.dp) - keyboard_height(self.dp)
            overlap = before.bounds.y1 + 16 * self.dp - keyboard_top
            if overlap > 0:
                self._state.set_scroll(BODY_KEY, self._state.scroll_of(BODY_KEY) + overlap)
                self._changed()

    def toggle_var(self, name: str) -> None:
        self._state.vars[name] = not bool(self._state.vars.get(name))
        self._changed()

    def set_var(self, name: str, value) -> None:
        self._state.vars[name] = value
        self._changed()

    def set_page(self, key: str, var: str | None, page: int) -> None:
        if var:
            self._state.vars[var] = page
        else:
            self._state.pages[key] = page
        self._changed()

    def choose(self, effects, context: dict) -> None:
        """An option or button of a modal: run its effects, then close the modal unless they opened another."""
        opened = self._state.modal
        run_effects(self._state, effects, context)
        if self._state.modal is opened:
            self._state.close_modal()
        self._changed()

    def system(self, button: str) -> None:
        if button == "back":
            self._state.back()
        elif button == "home":
            self._state.home()
        self._changed()

    def press_key(self, code: str) -> None:
        focus, kb = self._state.focus_info, self._state.keyboard
        if focus is None or not kb.visible:
            return
        text = self._state.vars.get(focus.var)
        text = "" if text is None else str(text)
        if code == "shift":
            kb.shift = not kb.shift
        elif code == "symbols":
            kb.page, kb.shift = "symbols", False
        elif code == "letters":
            kb.page = "letters"
        elif code == "backspace":
            text = text[:-1]
        elif code == "space":
            text += " "
        elif code == "enter":
            if focus.multiline:
                text += "\n"
            else:
                self._state.vars[focus.var] = text
                submit, context = focus.on_submit, focus.context
                self._state.blur()
                run_effects(self._state, submit, context)
                self._changed()
                return
        elif len(code) == 1:
            if code.isalpha():
                text += code.upper() if kb.shift else code.lower()
                kb.shift = False
            else:
                text += code
        self._state.vars[focus.var] = text
        self._changed()
