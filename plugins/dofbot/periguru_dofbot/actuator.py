"""Actuator `dofbot`: a Yahboom DOFBOT SE holding a capacitive stylus taps, presses and swipes the
phone. A point of the screenshot becomes a point of the arm's frame through the rig's calibration
(periguru.rig.calibration), a stylus motion through periguru.rig.trajectory's Planner, and servo
commands through periguru_dofbot.arm, which checks every limit before the arm moves."""

from __future__ import annotations

import numpy as np

from periguru.actions import Back, Finish, LongPress, Scroll, Tap, Text, format_action
from periguru.episode import Outcome
from periguru.errors import ActionError
from periguru.geometry import Box, Point
from periguru.rig.calibration import Calibration, calibration_path, require_calibration
from periguru.rig.kinematics import UnreachableError
from periguru.rig.trajectory import Motion, Planner
from periguru.screen import Screen
from periguru.targets import point_on_screen, touch_point

from . import bus as servo_bus
from .arm import DofbotArm, Safety, ServoMap, UnsafeMotion, servo_geometry
from .settings import DofbotSettings

HOW_TO_CALIBRATE = "periguru calibrate +rig=dofbot"


def touch_area(calibration: Calibration, margin: float = 0.005) -> tuple[float, float, float, float]:
    width, height = calibration.screen_size
    corners = np.array([calibration.to_arm(u, v) for u, v in ((0, 0), (width, 0), (width, height), (0, height))])
    return (
        corners[:, 0].min() - margin,
        corners[:, 0].max() + margin,
        corners[:, 1].min() - margin,
        corners[:, 1].max() + margin,
    )


class DofbotActuator:
    def __init__(self, session=None):
        self.settings = s = DofbotSettings.from_dict(getattr(session, "rig", None))
        self.bus = (
            session.shared("dofbot-bus", lambda: servo_bus.open_bus(s.i2c_device, s.address))
            if session
            else servo_bus.open_bus(s.i2c_device, s.address)
        )
        path = calibration_path(s.arm_id, s.calibration_dir or None, s.calibration_path or None)
        self.calibration = require_calibration(path, s.arm_id, HOW_TO_CALIBRATE)
        servos = ServoMap(tuple(s.servo_signs), tuple(s.servo_offsets_deg), s.gripper_deg)
        self.geometry = servo_geometry(servos)
        self.planner = Planner(
            self.geometry,
            s.glass_z,
            s.tip_radius,
            Motion(
                hover_height=s.hover_height,
                press_depth=s.press_depth,
                tap_hold=s.tap_hold_s,
                long_press_hold=s.long_press_s,
            ),
        )
        safety = Safety(
            s.glass_z,
            s.tip_radius,
            s.max_press_depth,
            tuple(s.workspace),
            touch_area(self.calibration),
            s.max_servo_speed_dps,
            s.stop_file,
        )
        self.arm = DofbotArm(self.bus, self.geometry, servos, safety, np.radians(s.park_deg))
        self.arm.home()

    # ------------------------------------------------------------------ the protocol
    def perform(self, action, screen: Screen) -> Outcome:
        try:
            return self._perform(action, screen)
        except ActionError as problem:
            return Outcome(False, str(problem), changed=False, reason=problem.reason)
        except (UnreachableError, UnsafeMotion) as problem:
            return Outcome(
                False, f"the arm cannot do {format_action(action)}: {problem}", changed=False, reason="unreachable"
            )

    def _perform(self, action, screen: Screen) -> Outcome:
        if isinstance(action, (Tap, LongPress)):
            point = self._point_of(action.target, screen)
            self._press(
                point, screen, self.settings.long_press_s if isinstance(action, LongPress) else self.settings.tap_hold_s
            )
            return Outcome(True, "", point)
        if isinstance(action, Scroll):
            start, end = self._scroll_line(action, screen)
            self.arm.run(
                self.planner.swipe(
                    self.arm.q, self._to_arm(start, screen), self._to_arm(end, screen), final=self.arm.park
                )
            )
            return Outcome(True, "", start, end)
        if isinstance(action, Back):
            fx, fy = self.settings.back_point
            point = Point(fx * screen.width, fy * screen.height)
            self._press(point, screen, self.settings.tap_hold_s)
            return Outcome(True, "", point)
        if isinstance(action, Text):
            return self._type(action.text, screen)
        if isinstance(action, Finish):
            return Outcome(True)
        return Outcome(False, f"the arm cannot perform {format_action(action)}", reason="error")

    # ------------------------------------------------------------------ where
    def _to_arm(self, point: Point, screen: Screen) -> tuple[float, float]:
        return self.calibration.to_arm(point.x, point.y, screen.width or None, screen.height or None)

    def _press(self, point: Point, screen: Screen, hold: float) -> None:
        x, y = self._to_arm(point, screen)
        self.arm.run(self.planner.press(self.arm.q, x, y, hold, final=self.arm.park))

    def _point_of(self, target, screen: Screen) -> Point:
        return point_on_screen(touch_point(target, screen), screen.width, screen.height)

    def _scroll_line(self, action: Scroll, screen: Screen) -> tuple[Point, Point]:
        area = Box(0, 0.08 * screen.height, screen.width, 0.9 * screen.height)
        if action.target is not None:
            box = screen.element(action.target).box
            x0, y0 = max(box.x0, area.x0), max(box.y0, area.y0)
            area = Box(x0, y0, max(x0 + 1, min(box.x1, area.x1)), max(y0 + 1, min(box.y1, area.y1)))
        c, f = area.center, self.settings.scroll_fraction / 2
        if action.direction in ("up", "down"):
            sign = 1 if action.direction == "down" else -1
            return Point(c.x, c.y + sign * f * area.height), Point(c.x, c.y - sign * f * area.height)
        sign = 1 if action.direction == "right" else -1
        return Point(c.x + sign * f * area.width, c.y), Point(c.x - sign * f * area.width, c.y)

    # ------------------------------------------------------------------ typing
    def _type(self, text: str, screen: Screen) -> Outcome:
        """Tap each character's key, found by its label in the lower part of the perceived screen."""
        keys = {}
        for element in screen.walk():
            label = (element.text or "").strip().lower()
            if label and element.box.center.y > 0.55 * screen.height:
                keys.setdefault("space" if label == "space" else label, element.box.center)
        missing = sorted({c for c in text.lower() if ("space" if c == " " else c) not in keys})
        if missing:
            return Outcome(
                False,
                f"no key for {', '.join(map(repr, missing))} on the screen: tap a text field so the "
                "keyboard opens, or switch its page",
                changed=False,
                reason="cannot_type",
            )
        last = None
        for char in text.lower():
            last = keys["space" if char == " " else char]
            self._press(last, screen, self.settings.tap_hold_s)
        return Outcome(True, "", last)
