"""Actuator `direct`: software touches on the simulated phone (the paper's Plan SR execution).

An element id becomes the centre of that element in the *perceived* screen; a point stays a point.
With `snap_to_interactive` the point moves onto the nearest interactive ground-truth node, as the
paper's Plan SR does, so that a well-chosen element never fails on a few pixels.
"""

from __future__ import annotations

from ... import hookimpl
from ...actions import Back, Finish, LongPress, Scroll, Tap, Text
from ...episode import Outcome
from ...errors import ActionError, PluginError
from ...geometry import Box, Point
from ...screen import Screen
from ...targets import point_on_screen, touch_point
from ..runtime.gestures import long_press_events, swipe_events, tap_events
from ..runtime.keyboard import find_key, plan_typing

MAX_TEXT_CHARS = 500  # one Text() types at most this many keys


class DirectActuator:
    simulated = True  # nothing it touches is real: the guard applies guard.simulated

    def __init__(
        self,
        session=None,
        snap_to_interactive: bool = True,
        tap_hold_s: float = 0.08,
        long_press_s: float = 0.8,
        swipe_s: float = 0.4,
        scroll_fraction: float = 0.5,
    ):
        phone = getattr(session, "phone", None)
        if phone is None:
            raise PluginError(
                "the direct actuator drives the simulated phone, and this run has none: run a "
                "simulated task (task.id=...), or pick an actuator for a real phone"
            )
        if not 0.1 <= scroll_fraction <= 0.9:
            raise PluginError(f"scroll_fraction must be between 0.1 and 0.9, not {scroll_fraction}")
        self.phone = phone
        self.snap = snap_to_interactive
        self.tap_hold_s, self.long_press_s, self.swipe_s = tap_hold_s, max(long_press_s, 0.5), swipe_s
        self.scroll_fraction = scroll_fraction

    # ------------------------------------------------------------------ the protocol
    def perform(self, action, screen: Screen) -> Outcome:
        if isinstance(action, (Tap, LongPress)):
            return self._press(action, screen)
        if isinstance(action, Text):
            return self._type(action.text, screen)
        if isinstance(action, Scroll):
            return self._scroll(action, screen)
        if isinstance(action, Back):
            before = self.phone.version
            self.phone.back()
            return Outcome(True, changed=self.phone.version != before)
        if isinstance(action, Finish):
            return Outcome(True)
        return Outcome(False, f"the direct actuator cannot perform {action!r}", changed=False, reason="error")

    # ------------------------------------------------------------------ taps
    def _scale(self, screen: Screen) -> tuple[float, float]:
        width = screen.width or self.phone.width
        height = screen.height or self.phone.height
        return self.phone.width / width, self.phone.height / height

    def _point_of(self, target, screen: Screen) -> Point:
        """Where on the phone to touch; BadTargetError or NoElementError when the target is not one."""
        point = touch_point(target, screen)
        sx, sy = self._scale(screen)
        return point_on_screen(Point(point.x * sx, point.y * sy), self.phone.width, self.phone.height)

    def _snapped(self, point: Point, long: bool) -> Point:
        """The point itself when it lies on something interactive, else the nearest point on the
        nearest interactive ground-truth node."""
        nodes = [n for n in self.phone.nodes() if (n.long_clickable if long else n.clickable)]
        if long and not nodes:
            nodes = [n for n in self.phone.nodes() if n.clickable]
        if not nodes:
            return point
        boxes = [n.hit.clipped(self.phone.width, self.phone.height) if n.hit else n.bounds for n in nodes]
        if any(b.contains(point) for b in boxes):
            return point
        best = min(boxes, key=lambda b: b.distance_to(point))
        inset = min(4 * self.phone.dp, best.width / 2, best.height / 2)
        return Point(
            min(max(point.x, best.x0 + inset), best.x1 - inset), min(max(point.y, best.y0 + inset), best.y1 - inset)
        )

    def _press(self, action, screen: Screen) -> Outcome:
        long = isinstance(action, LongPress)
        try:
            point = self._point_of(action.target, screen)
        except ActionError as problem:
            return Outcome(False, str(problem), changed=False, reason=problem.reason)
        if self.snap:
            point = self._snapped(point, long)
        x = min(max(point.x, 0.0), self.phone.width - 1.0)
        y = min(max(point.y, 0.0), self.phone.height - 1.0)
        before = self.phone.version
        events = long_press_events(x, y, hold=self.long_press_s) if long else tap_events(x, y, hold=self.tap_hold_s)
        self.phone.touch(events)
        where = Point(round(x, 1), round(y, 1))
        if self.phone.last_hit is None:
            what = "long press" if long else "tap"
            return Outcome(
                False,
                f"the {what} at ({x:.0f}, {y:.0f}) touched nothing that responds",
                where,
                changed=self.phone.version != before,
                reason="touched_nothing",
            )
        if self.phone.version == before:
            return Outcome(True, "nothing changed on the screen", where, changed=False, reason="nothing_changed")
        return Outcome(True, "", where, changed=True)

    # ------------------------------------------------------------------ typing
    def _type(self, text: str, screen: Screen) -> Outcome:
        if len(text) > MAX_TEXT_CHARS:  # each key is a touch and a new layout: bounded, and said
            return Outcome(
                False,
                f"cannot type {len(text)} characters at once: at most {MAX_TEXT_CHARS} per Text()",
                changed=False,
                reason="cannot_type",
            )
        if not self.phone.keyboard_visible:
            return Outcome(False, "no keyboard on screen: tap a text field first", changed=False, reason="no_keyboard")
        try:
            plan_typing(text)
        except ValueError as exc:
            return Outcome(False, f"cannot type {text!r}: {exc}", changed=False, reason="cannot_type")
        last = None
        before = self.phone.version
        for code in plan_typing(text, self.phone.keyboard_page, self.phone.keyboard_shift):
            key = find_key(self.phone.keyboard_keys(), code)
            if key is None:
                return Outcome(
                    False,
                    "the keyboard closed while typing"
                    if not self.phone.keyboard_visible
                    else f"no key for {code!r} on the keyboard",
                    changed=self.phone.version != before,
                    reason="cannot_type",
                )
            c = key.box.center
            self.phone.touch(tap_events(c.x, c.y, hold=self.tap_hold_s))
            last = Point(round(c.x, 1), round(c.y, 1))
        return Outcome(True, "", last, changed=self.phone.version != before)

    # ------------------------------------------------------------------ scrolling
    def _scroll(self, action: Scroll, screen: Screen) -> Outcome:
        phone = self.phone
        dp = phone.dp
        top, bottom = 80 * dp, phone.nav_bar_box.y0
        if phone.keyboard_visible:
            bottom = min(k.box.y0 for k in phone.keyboard_keys()) - 8 * dp
        area = Box(0, top, phone.width, max(top + 1, bottom))
        if action.target is not None:
            try:
                element = screen.element(action.target)
            except ActionError as problem:
                return Outcome(False, f"{problem}: nothing to scroll", changed=False, reason=problem.reason)
            sx, sy = self._scale(screen)
            box = element.box.scaled(sx, sy)
            x0, y0 = max(box.x0, area.x0), max(box.y0, area.y0)
            area = Box(x0, y0, max(x0 + 1, min(box.x1, area.x1)), max(y0 + 1, min(box.y1, area.y1)))
        margin = 24 * dp
        cx = min(max(area.center.x, margin), phone.width - margin)
        cy = area.center.y
        if action.direction in ("up", "down"):
            half = area.height * self.scroll_fraction / 2
            sign = 1 if action.direction == "down" else -1
            start, end = Point(cx, cy + sign * half), Point(cx, cy - sign * half)
        else:
            half = min(area.width, phone.width - 2 * margin) * self.scroll_fraction / 2
            sign = 1 if action.direction == "right" else -1
            start, end = Point(cx + sign * half, cy), Point(cx - sign * half, cy)
        before = phone.version
        phone.touch(swipe_events(start.x, start.y, end.x, end.y, self.swipe_s))
        moved = phone.version != before
        feedback = "" if moved else f"nothing moved: the screen cannot scroll {action.direction} here"
        return Outcome(
            True,
            feedback,
            Point(round(start.x, 1), round(start.y, 1)),
            Point(round(end.x, 1), round(end.y, 1)),
            changed=moved,
            reason="" if moved else "cannot_scroll",
        )


@hookimpl
def register_actuators(register):
    register("direct", DirectActuator)
