"""Checks that a camera frame, and the screen warped out of it, can be read: not too dark, and no
glare (a saturated patch) hiding part of the screen."""

from __future__ import annotations

import cv2
import numpy as np

from ..errors import RectifyError

DIM_LEVEL = 25  # a frame whose median is below this is dim: the room unlit, or underexposed
DARK_LEVEL = 40  # the brightest 1% of a usable frame or screen is above this (of 255)
SATURATED_LEVEL = 250  # a pixel whose darkest channel reaches this has clipped: glare or overexposure
CHECK_WIDTH = 270  # the screen is checked at this width: enough to see a glare patch, cheap


def luminance(image: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(image, cv2.COLOR_RGB2GRAY) if image.ndim == 3 else image


def largest_saturated_share(image: np.ndarray) -> float:
    """The largest connected patch whose darkest channel has clipped, as a share of the image (at
    CHECK_WIDTH px wide: fine enough to see a glare patch, cheap)."""
    height, width = image.shape[:2]
    if width > CHECK_WIDTH * 1.5:
        image = cv2.resize(
            image, (CHECK_WIDTH, max(1, round(height * CHECK_WIDTH / width))), interpolation=cv2.INTER_AREA
        )
    darkest_channel = image.min(axis=2) if image.ndim == 3 else image
    saturated = (cv2.blur(darkest_channel, (3, 3)) >= SATURATED_LEVEL).astype(np.uint8)
    count, _, stats, _ = cv2.connectedComponentsWithStats(saturated, connectivity=8)
    largest = int(stats[1:, cv2.CC_STAT_AREA].max()) if count > 1 else 0
    return largest / float(saturated.size)


def dim_error(image: np.ndarray, missing: str) -> RectifyError | None:
    """Where nothing was found in a frame whose middle brightness is low (a dark room around a
    self-lit screen), the light is the likelier cause than a missing phone."""
    middle = float(np.median(luminance(image)[::4, ::4]))
    if middle >= DIM_LEVEL:
        return None
    return RectifyError(
        f"the camera frame is too dark to find {missing} (half of it below {middle:.0f} of 255): "
        f"turn the light on or raise the camera's exposure",
        "dark",
        retry=True,
    )


def check_frame_lit(image: np.ndarray) -> None:
    """A frame too dark for anything to be found in it."""
    brightest = float(np.percentile(luminance(image)[::4, ::4], 99))
    if brightest < DARK_LEVEL:
        raise RectifyError(
            f"the camera frame is dark (its brightest 1% at {brightest:.0f} of 255): turn "
            f"the light on, raise the camera's exposure, or wake the phone",
            "dark",
            retry=True,
        )


def check_screen_readable(screen: np.ndarray, max_glare: float) -> None:
    """The warped screen: lit (a screen that is off or asleep is dark), and no saturated patch larger
    than `max_glare` of its area (small specular dots are tolerated)."""
    height, width = screen.shape[:2]
    small = cv2.resize(screen, (CHECK_WIDTH, max(1, round(height * CHECK_WIDTH / width))), interpolation=cv2.INTER_AREA)
    gray = luminance(small)
    brightest = float(np.percentile(gray, 99))
    if brightest < DARK_LEVEL:
        raise RectifyError(
            f"the screen is dark in the camera frame (its brightest 1% at {brightest:.0f} of "
            f"255): the phone's screen may be off or asleep, or the frame underexposed; wake "
            f"the phone or raise the exposure",
            "dark",
            retry=True,
        )
    fraction = largest_saturated_share(small)
    if fraction > max_glare:
        raise RectifyError(
            f"glare: a saturated patch covers {100 * fraction:.1f}% of the screen (at most "
            f"{100 * max_glare:.1f}% is tolerated), hiding what is under it; move the light, tilt "
            f"the camera, or lower its exposure",
            "glare",
            retry=True,
        )
