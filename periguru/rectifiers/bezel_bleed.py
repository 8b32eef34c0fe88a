"""The bezel's bleed into the warped screen's border: the camera's blur and the warp's interpolation mix
the dark bezel into the screen's outermost pixels (about a camera pixel and a half, a few screenshot
pixels), drawing a dark frame round the screen that a detector takes for the outline of whatever touches
the screen's sides. Those pixels are replaced by the first ones inside that show only the screen."""

from __future__ import annotations

import math

import numpy as np

from .screen_quad import ScreenQuad

BLEED_CAMERA_PX = 2.0  # the default reach of the bleed, in camera pixels (blur sigma ~0.6 px, antialiasing, warp)


def check_bleed(camera_px: float) -> float:
    if not camera_px >= 0:
        raise ValueError(f"bezel_bleed is a distance in camera pixels, 0 or more (0: keep the border), not {camera_px}")
    return float(camera_px)


def bleed_px(quad: ScreenQuad, camera_px: float) -> int:
    """Screenshot pixels the bleed reaches: `camera_px` times the screenshot pixels per camera pixel
    along the screen's shorter sampling (the more magnified side)."""
    if camera_px <= 0:
        return 0
    sides = quad.side_lengths()  # top, right, bottom, left
    width, height = quad.size
    magnification = max(width / max(min(sides[0], sides[2]), 1.0), height / max(min(sides[1], sides[3]), 1.0))
    return min(math.ceil(camera_px * magnification), min(width, height) // 8)


def without_bezel_bleed(screen: np.ndarray, quad: ScreenQuad, camera_px: float = BLEED_CAMERA_PX) -> np.ndarray:
    """The screen with its outer `bleed_px` rows and columns copied from the first row or column inside."""
    k = bleed_px(quad, camera_px)
    if k <= 0:
        return screen
    out = screen.copy()
    out[:, :k] = out[:, k : k + 1]
    out[:, -k:] = out[:, -k - 1 : -k]
    out[:k] = out[k : k + 1]
    out[-k:] = out[-k - 1 : -k]
    return out
