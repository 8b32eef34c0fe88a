"""The calibration screen the simulated phone shows while the rig calibrates: plain light grey with a
faint grid, and a dark dot wherever it is touched (what a calibration app on a real phone would draw).
It takes the phone's touches and shows pixels, which is all the rig asks of a phone."""

from __future__ import annotations

import cv2
import numpy as np

from periguru.sim.runtime.gestures import TouchEvent

BACKGROUND, GRID, DOT = 236, 215, 30
DOT_RADIUS_MM = 1.6


class CalibrationScreen:
    def __init__(self, width: int = 1080, height: int = 2340, screen_width_mm: float = 71.0):
        self.width, self.height = int(width), int(height)
        self.dot_radius = max(3, round(DOT_RADIUS_MM * self.width / screen_width_mm))
        self.version = 0
        self.dots: list[tuple[float, float]] = []
        self._image = np.full((self.height, self.width, 3), BACKGROUND, np.uint8)
        step = self.width // 6
        for x in range(step, self.width, step):
            self._image[:, x - 1 : x + 1] = GRID
        for y in range(step, self.height, step):
            self._image[y - 1 : y + 1, :] = GRID

    def touch(self, events) -> None:
        for event in events:
            if not isinstance(event, TouchEvent):
                raise TypeError(f"the calibration screen takes TouchEvents, not {event!r}")
            if event.kind == "down":
                self.dots.append((event.x, event.y))
                cv2.circle(self._image, (round(event.x), round(event.y)), self.dot_radius, (DOT,) * 3, -1, cv2.LINE_AA)
                self.version += 1

    def screenshot(self) -> np.ndarray:
        return self._image.copy()
