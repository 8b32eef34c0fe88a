"""The screen's four corners in a camera frame, the checks that keep a wrong quad from becoming a
screenshot, and the perspective warp from the frame to an upright screenshot."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from ..errors import RectifyError

CORNER_NAMES = ("top-left", "top-right", "bottom-right", "bottom-left")
MIN_CORNER_ANGLE_DEG = 30.0  # a rectangle seen at any sane camera angle keeps its corners wider than this


@dataclass(frozen=True)
class ScreenQuad:
    """`corners`: the screen's top-left, top-right, bottom-right, bottom-left corners in frame pixels
    (4×2, sub-pixel); `size`: the screenshot to warp to, (width, height)."""

    corners: np.ndarray
    size: tuple[int, int]

    @property
    def target(self) -> np.ndarray:
        width, height = self.size
        return np.array([[0, 0], [width, 0], [width, height], [0, height]], np.float64)

    @property
    def homography(self) -> np.ndarray:
        """Frame pixels → screenshot pixels (corner to corner; pixel edges, not centres)."""
        return cv2.getPerspectiveTransform(self.corners.astype(np.float32), self.target.astype(np.float32))

    def side_lengths(self) -> np.ndarray:
        return np.linalg.norm(self.corners - np.roll(self.corners, -1, axis=0), axis=1)

    def warp(self, image: np.ndarray) -> np.ndarray:
        # A pixel's centre sits half a pixel inside its corner: shift so that output pixel (0, 0)
        # samples the frame where the screenshot's pixel (0, 0) centre lies.
        shift = np.array([[1, 0, -0.5], [0, 1, -0.5], [0, 0, 1]])
        inverse = np.linalg.inv(shift @ self.homography)
        flags = cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP
        return cv2.warpPerspective(image, inverse, self.size, flags=flags, borderMode=cv2.BORDER_REPLICATE)


def signed_area(points: np.ndarray) -> float:
    """Shoelace area; positive when the points run clockwise on the image (y pointing down)."""
    x, y = points[:, 0], points[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def corner_angles_deg(points: np.ndarray) -> np.ndarray:
    before, after = np.roll(points, 1, axis=0) - points, np.roll(points, -1, axis=0) - points
    cosine = np.sum(before * after, axis=1) / (np.linalg.norm(before, axis=1) * np.linalg.norm(after, axis=1) + 1e-12)
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))


def check_quad(quad: ScreenQuad, frame_size: tuple[int, int], min_screen_px: float, how: str) -> None:
    """Raise a RectifyError unless the quad is a plausible screen: finite, convex, clockwise, inside
    the frame and large enough to read. `how` says how it was found, for the messages."""
    corners = quad.corners
    if corners.shape != (4, 2) or not np.all(np.isfinite(corners)):
        raise RectifyError(
            f"the {how} gave no finite screen corners (a degenerate fit); check that the "
            f"whole phone is in view and sharp",
            "implausible",
            retry=True,
        )
    if signed_area(corners) <= 0 or not cv2.isContourConvex(corners.astype(np.float32)):
        raise RectifyError(
            f"the {how} gave a screen outline that is not a convex quadrilateral "
            f"(corners {np.round(corners).astype(int).tolist()}): an implausible fit, not "
            f"a screen; check the camera sees the phone's front, whole and in focus",
            "implausible",
            retry=True,
        )
    angles = corner_angles_deg(corners)
    if angles.min() < MIN_CORNER_ANGLE_DEG:
        raise RectifyError(
            f"the {how} gave a screen outline with a {angles.min():.0f}° corner (a "
            f"rectangle seen by the camera keeps its corners above {MIN_CORNER_ANGLE_DEG:.0f}°): "
            f"an implausible fit; look at the phone less obliquely",
            "implausible",
            retry=True,
        )
    width, height = frame_size
    margin = 2.0
    outside = [
        name
        for name, (x, y) in zip(CORNER_NAMES, corners)
        if not (-margin <= x <= width + margin and -margin <= y <= height + margin)
    ]
    if outside:
        raise RectifyError(
            f"the screen's {', '.join(outside)} corner{'s are' if len(outside) > 1 else ' is'} "
            f"outside the camera's view ({width}x{height}): only part of the phone is in "
            f"the frame; move the camera or the phone so that the whole screen shows",
            "partial",
        )
    shortest = float(quad.side_lengths().min())
    if shortest < min_screen_px:
        raise RectifyError(
            f"the screen is only {shortest:.0f} px across in the camera frame (at least "
            f"{min_screen_px:.0f} px are needed to read it): move the camera closer, zoom "
            f"in or raise its resolution",
            "too_small",
        )
