"""The phone case (holder plate) the camera looks at: the screen's physical size and the ArUco
markers printed around it. The MuJoCo scene draws exactly this; the `markers` rectifier reads it;
a real rig prints `PhoneCase().marker_sheet()` and measures the same distances."""
from __future__ import annotations

from dataclasses import dataclass, field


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
            layout = _corner_markers(self.screen_width_mm, self.screen_height_mm, self.marker_side_mm, self.marker_gap_mm)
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
