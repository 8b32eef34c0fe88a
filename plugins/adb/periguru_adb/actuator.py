"""Actuator `adb`: software touches on a real Android phone through `adb shell input`.

Tap -> `input tap x y`; Long_press -> `input swipe x y x y <ms>` (a swipe that does not move);
Scroll -> `input swipe` across the element (or the screen) with the finger moving against the
direction; Back -> `input keyevent KEYCODE_BACK`; Text -> `input text` and friends
(periguru_adb.text_input). Points are in the screenshot's pixels, scaled to the phone's.
"""

from __future__ import annotations

import time

from periguru.actions import Back, Finish, LongPress, Scroll, Tap, Text, format_action
from periguru.episode import Outcome
from periguru.errors import ActionError, PluginError
from periguru.geometry import Box, Point
from periguru.screen import Screen
from periguru.targets import point_on_screen, touch_point

from .device import shared_device
from .text_input import ADB_KEYBOARD, shell_commands


class AdbActuator:
    def __init__(
        self,
        session=None,
        serial: str = "",
        adb: str = "",
        timeout_s: float = 0.0,
        long_press_ms: int = 800,
        swipe_ms: int = 400,
        scroll_fraction: float = 0.5,
        settle_s: float = 0.6,
    ):
        if not 0.1 <= scroll_fraction <= 0.9:
            raise PluginError(f"scroll_fraction must be between 0.1 and 0.9, not {scroll_fraction}")
        self.device = shared_device(session, adb, serial, timeout_s)
        self.long_press_ms, self.swipe_ms = max(int(long_press_ms), 500), int(swipe_ms)
        self.scroll_fraction, self.settle_s = scroll_fraction, settle_s
        self._adb_keyboard: bool | None = None

    def perform(self, action, screen: Screen) -> Outcome:
        """A phone lost over adb raises its one-line AdbError: the agent ends the episode there."""
        try:
            outcome = self._perform(action, screen)
        except ActionError as problem:
            return Outcome(False, str(problem), changed=False, reason=problem.reason)
        if self.settle_s > 0:
            time.sleep(self.settle_s)  # let the phone's animation end before the next screenshot
        return outcome

    def _perform(self, action, screen: Screen) -> Outcome:
        if isinstance(action, (Tap, LongPress)):
            x, y = self._point_of(action.target, screen)
            if isinstance(action, Tap):
                self.device.shell(f"input tap {x} {y}")
            else:
                self.device.shell(f"input swipe {x} {y} {x} {y} {self.long_press_ms}")
            return Outcome(True, "", Point(x, y))
        if isinstance(action, Scroll):
            (x0, y0), (x1, y1) = self._scroll_line(action, screen)
            self.device.shell(f"input swipe {x0} {y0} {x1} {y1} {self.swipe_ms}")
            return Outcome(True, "", Point(x0, y0), Point(x1, y1))
        if isinstance(action, Back):
            self.device.shell("input keyevent KEYCODE_BACK")
            return Outcome(True)
        if isinstance(action, Text):
            return self._type(action.text)
        if isinstance(action, Finish):
            return Outcome(True)
        return Outcome(False, f"the adb actuator cannot perform {format_action(action)}", reason="error")

    # ------------------------------------------------------------------ where
    def _scale(self, screen: Screen) -> tuple[float, float]:
        width, height = self.device.screen.width, self.device.screen.height
        if (screen.width > screen.height) != (width > height):  # the phone is turned sideways
            width, height = height, width
        return width / (screen.width or width), height / (screen.height or height)

    def _point_of(self, target, screen: Screen) -> tuple[int, int]:
        point = point_on_screen(touch_point(target, screen), screen.width, screen.height)
        sx, sy = self._scale(screen)
        x, y = point.x * sx, point.y * sy
        return round(x), round(y)

    def _scroll_line(self, action: Scroll, screen: Screen) -> tuple[tuple[int, int], tuple[int, int]]:
        sx, sy = self._scale(screen)
        width, height = screen.width * sx, screen.height * sy
        dp = self.device.screen.dp
        area = Box(0, 80 * dp, width, max(80 * dp + 1, height - 64 * dp))  # clear of status and nav bars
        if action.target is not None:
            box = screen.element(action.target).box.scaled(sx, sy)
            x0, y0 = max(box.x0, area.x0), max(box.y0, area.y0)
            area = Box(x0, y0, max(x0 + 1, min(box.x1, area.x1)), max(y0 + 1, min(box.y1, area.y1)))
        c = area.center
        if action.direction in ("up", "down"):
            half = area.height * self.scroll_fraction / 2
            sign = 1 if action.direction == "down" else -1
            start, end = (c.x, c.y + sign * half), (c.x, c.y - sign * half)
        else:
            half = area.width * self.scroll_fraction / 2
            sign = 1 if action.direction == "right" else -1
            start, end = (c.x + sign * half, c.y), (c.x - sign * half, c.y)
        return (round(start[0]), round(start[1])), (round(end[0]), round(end[1]))

    # ------------------------------------------------------------------ typing
    def _unicode_ok(self) -> bool:
        if self._adb_keyboard is None:
            current = self.device.shell("settings get secure default_input_method").strip()
            self._adb_keyboard = current == ADB_KEYBOARD
        return self._adb_keyboard

    def _type(self, text: str) -> Outcome:
        commands = shell_commands(text, unicode_ok=False)
        if isinstance(commands, str):
            commands = shell_commands(text, unicode_ok=self._unicode_ok())
        if isinstance(commands, str):
            return Outcome(
                False,
                f"cannot type {commands!r} over adb: `input text` sends plain ASCII only; "
                f"install ADBKeyBoard and make it the phone's keyboard ({ADB_KEYBOARD}) "
                "for other characters",
                changed=False,
                reason="cannot_type",
            )
        for command in commands:
            self.device.shell(command)
        return Outcome(True)
