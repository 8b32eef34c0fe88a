"""The phone case (holder plate) the camera looks at: the screen's physical size and the ArUco
markers printed around it. The MuJoCo scene draws exactly this; the `markers` rectifier reads it;
a real rig prints `PhoneCase().marker_sheet()` and measures the same distances."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Marker:
    """One square ArUco marker: its id and its centre in millimetres from the screen's top-left
    corner (x to the right, y down, in the screen's own orientation)."""

    id: int
    x_mm: float
    y_mm: float


def _corner_markers(width_mm: float, height_mm: float, side_mm: float, gap_mm: float) -> tuple[Marker, ...]:
    offset = gap_mm + side_mm / 2
    return (
        Marker(0, -offset, -offset),
        Marker(1, width_mm + offset, -offset),
        Marker(2, width_mm + offset, height_mm + offset),
        Marker(3, -offset, height_mm + offset),
    )


@dataclass(frozen=True)
class PhoneCase:
    """A 1080×2340 phone with a 71 × 154 mm screen lying in a holder plate with four markers, one
    beyond each corner of the screen (ids 0..3 clockwise from the top-left)."""

    screen_width_mm: float = 71.0
    screen_height_mm: float = 154.0
    screen_width_px: int = 1080
    screen_height_px: int = 2340
    marker_side_mm: float = 12.0
    marker_gap_mm: float = 6.0  # from the glass's edge to the marker's nearest edge
    dictionary: str = "DICT_4X4_50"  # an attribute of cv2.aruco
    markers: tuple[Marker, ...] = field(default=())

    def __post_init__(self):
        if not self.markers:
            layout = _corner_markers(
                self.screen_width_mm, self.screen_height_mm, self.marker_side_mm, self.marker_gap_mm
            )
            object.__setattr__(self, "markers", layout)

    @property
    def px_per_mm(self) -> tuple[float, float]:
        return self.screen_width_px / self.screen_width_mm, self.screen_height_px / self.screen_height_mm

    def mm_to_px(self, x_mm: float, y_mm: float) -> tuple[float, float]:
        """A point on the case, in the screenshot's pixels (outside the screen for the markers)."""
        sx, sy = self.px_per_mm
        return x_mm * sx, y_mm * sy

    def px_to_mm(self, x_px: float, y_px: float) -> tuple[float, float]:
        sx, sy = self.px_per_mm
        return x_px / sx, y_px / sy

    def marker_corners_mm(self, marker: Marker) -> list[tuple[float, float]]:
        """The marker's four corners in the order OpenCV's ArUco detector reports them:
        top-left, top-right, bottom-right, bottom-left (in the screen's orientation)."""
        h = self.marker_side_mm / 2
        return [
            (marker.x_mm - h, marker.y_mm - h),
            (marker.x_mm + h, marker.y_mm - h),
            (marker.x_mm + h, marker.y_mm + h),
            (marker.x_mm - h, marker.y_mm + h),
        ]

    @property
    def marker_ids(self) -> tuple[int, ...]:
        return tuple(marker.id for marker in self.markers)

    def aruco_dictionary(self):
        """The OpenCV ArUco dictionary the markers come from."""
        import cv2

        return cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, self.dictionary))

    def sheet_extent_mm(self, margin_mm: float | None = None) -> tuple[float, float, float, float]:
        """The holder plate's (left, top, right, bottom) in mm from the screen's top-left corner: the
        markers and a white quiet zone of `margin_mm` (default half a marker) around them."""
        margin = self.marker_side_mm / 2 if margin_mm is None else margin_mm
        h = self.marker_side_mm / 2
        xs = [m.x_mm for m in self.markers] + [0.0, self.screen_width_mm]
        ys = [m.y_mm for m in self.markers] + [0.0, self.screen_height_mm]
        return min(xs) - h - margin, min(ys) - h - margin, max(xs) + h + margin, max(ys) + h + margin

    def marker_sheet(self, px_per_mm: float = 300 / 25.4, margin_mm: float | None = None) -> np.ndarray:
        """The holder plate as a grey image (white paper, black markers, the screen's outline in light
        grey), `px_per_mm` pixels per millimetre (default 300 dpi: print it at that size and measure)."""
        import cv2

        left, top, right, bottom = self.sheet_extent_mm(margin_mm)
        width, height = round((right - left) * px_per_mm), round((bottom - top) * px_per_mm)
        sheet = np.full((height, width), 255, np.uint8)
        corner = (round(-left * px_per_mm), round(-top * px_per_mm))
        far = (round((self.screen_width_mm - left) * px_per_mm), round((self.screen_height_mm - top) * px_per_mm))
        cv2.rectangle(sheet, corner, far, 200, max(1, round(px_per_mm / 2)))
        dictionary = self.aruco_dictionary()
        side = round(self.marker_side_mm * px_per_mm)
        for marker in self.markers:
            x0 = round((marker.x_mm - self.marker_side_mm / 2 - left) * px_per_mm)
            y0 = round((marker.y_mm - self.marker_side_mm / 2 - top) * px_per_mm)
            sheet[y0 : y0 + side, x0 : x0 + side] = cv2.aruco.generateImageMarker(dictionary, marker.id, side)
        return sheet
