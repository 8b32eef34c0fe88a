"""Clean-up of a warped screen, chosen by a rectifier's `light` parameter:
- gain: scales the screen so that its brightest 0.5% sit at a screenshot's white (a camera's
  exposure leaves a screen grey; black stays black), at most doubling it;
- flat_field: first evens out light that falls off across the screen, measured on the screen's own
  bright background, then gain;
- unsharp: gain, then an unsharp mask (as the paper's reference code) against the camera's blur;
- all: flat_field, gain and unsharp; none: the warped pixels as they are."""

from __future__ import annotations

import cv2
import numpy as np

LIGHT_CORRECTIONS = ("none", "gain", "flat_field", "unsharp", "all")
WHITE = 250.0  # a screenshot's white
MAX_GAIN = 2.0
MIN_BACKGROUND = 80  # a screen whose local maxima stay below this has no bright background to measure light on


def gain(image: np.ndarray) -> np.ndarray:
    brightest = float(np.percentile(cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)[::2, ::2], 99.5))
    factor = min(MAX_GAIN, max(1.0, WHITE / max(brightest, 1.0)))
    return image if factor == 1.0 else cv2.convertScaleAbs(image, alpha=factor)


def flat_field(image: np.ndarray) -> np.ndarray:
    height, width = image.shape[:2]
    small = cv2.resize(
        cv2.cvtColor(image, cv2.COLOR_RGB2GRAY), (max(1, width // 8), max(1, height // 8)), interpolation=cv2.INTER_AREA
    ).astype(np.float32)
    background = cv2.dilate(small, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (9, 9)))
    background = cv2.GaussianBlur(background, (0, 0), max(small.shape) / 12)
    if float(np.median(background)) < MIN_BACKGROUND:
        return image
    factor = np.clip(np.percentile(background, 95) / np.maximum(background, 1.0), 1.0, 2.5)
    factor = cv2.resize(factor, (width, height), interpolation=cv2.INTER_LINEAR)
    return cv2.convertScaleAbs(cv2.multiply(image.astype(np.float32), cv2.merge([factor] * 3)))


def unsharp_mask(image: np.ndarray, sigma: float = 2.0, amount: float = 0.6) -> np.ndarray:
    blurred = cv2.GaussianBlur(image, (0, 0), sigma)
    return cv2.addWeighted(image, 1.0 + amount, blurred, -amount, 0)


def correct_light(image: np.ndarray, how: str) -> np.ndarray:
    if how == "none":
        return image
    if how in ("flat_field", "all"):
        image = flat_field(image)
    image = gain(image)
    if how in ("unsharp", "all"):
        image = unsharp_mask(image)
    return image


def check_light_correction(how: str) -> str:
    if how not in LIGHT_CORRECTIONS:
        raise ValueError(f"light must be one of {', '.join(LIGHT_CORRECTIONS)}, not {how!r}")
    return how
