"""Sensor noise removed from the camera frame before the warp, chosen by a rectifier's `denoise`:
- bilateral (the default): an edge-preserving bilateral filter on the screen's part of the frame,
  at the camera's own resolution (the warp then upsamples the screen about twofold, and noise that
  survives it becomes grains a detector boxes as icons). Gentle: it averages only pixels within a
  few grey levels of each other (BILATERAL_SIGMA_COLOR), so the ~15-level step between a soft key
  and its keyboard survives (a strong filter, sigma 60, erased the keys); tens of ms;
- nl_means: OpenCV's non-local means, stronger on fine texture but about 5x slower (and it hides
  keys: at h=6 already, single exposures, the keyboard went unseen on 10 of 24 keyboard screens);
- none: the frame's pixels as they are (a noiseless camera, or a detector trained on noise).
MuJoCo rig, 40 held-out screens, bursts of 4 exposures (noise 2 grey levels a channel), before
bezel_bleed: perception F1@0.5 0.858 with none, 0.893 with bilateral; soft keyboards on 24 keyboard
screens: 21 found with none, 24 with bilateral. Single exposures: 13 with none, 11 with the old
sigma-60 filter, 24 with a gentle one (diameter 5-9, sigma 10-20)."""

from __future__ import annotations

import cv2
import numpy as np

from .screen_quad import ScreenQuad

DENOISERS = ("none", "bilateral", "nl_means")
BILATERAL_DIAMETER = 7  # camera px
BILATERAL_SIGMA_COLOR = 10.0  # grey levels: a few times the sensor's noise, below a key's step
BILATERAL_SIGMA_SPACE = 4.0
NL_MEANS_STRENGTH = 10.0
MARGIN_PX = 8  # camera px around the screen kept in the crop, so the filter sees past its edges


def check_denoise(how: str) -> str:
    if how not in DENOISERS:
        raise ValueError(f"denoise must be one of {', '.join(DENOISERS)}, not {how!r}")
    return how


def denoised(image: np.ndarray, how: str) -> np.ndarray:
    if how == "bilateral":
        return cv2.bilateralFilter(image, BILATERAL_DIAMETER, BILATERAL_SIGMA_COLOR, BILATERAL_SIGMA_SPACE)
    if how == "nl_means":
        return cv2.fastNlMeansDenoisingColored(image, None, NL_MEANS_STRENGTH, NL_MEANS_STRENGTH, 3, 7)
    return image


def warp_denoised(image: np.ndarray, quad: ScreenQuad, how: str) -> np.ndarray:
    """The quad warped to its screenshot, the screen's part of the frame denoised first (only that
    crop: the rest of the frame is never filtered)."""
    if how == "none":
        return quad.warp(image)
    height, width = image.shape[:2]
    x0, y0 = np.maximum(np.floor(quad.corners.min(axis=0)).astype(int) - MARGIN_PX, 0)
    x1, y1 = np.ceil(quad.corners.max(axis=0)).astype(int) + MARGIN_PX + 1
    x1, y1 = min(int(x1), width), min(int(y1), height)
    crop = denoised(np.ascontiguousarray(image[y0:y1, x0:x1]), how)
    return ScreenQuad(quad.corners - (x0, y0), quad.size).warp(crop)
