"""What the icon classifier sees of an icon: its box (and a margin) as a small square map of how far
each pixel's colour is from the background, so that a dark glyph on white and a light glyph on a
coloured bar look alike. Training and the plugin both use this one function."""

from __future__ import annotations

import math

import cv2
import numpy as np

from ...geometry import Box

INPUT_SIDE = 32
MARGIN = 0.1  # of the box's long side, on every side, so that the border is background
MIN_CONTRAST = 40.0  # colour distance (0..441) below which a crop is treated as flat


def icon_input(image: np.ndarray, box: Box, side: int = INPUT_SIDE) -> np.ndarray:
    """(side, side) float32 in [0, 1]: 0 is the background (the median colour of the crop's border),
    1 the colour farthest from it. A box with no pixels inside the image gives all zeros."""
    height, width = image.shape[:2]
    pad = MARGIN * max(box.width, box.height)
    x0, y0 = max(0, math.floor(box.x0 - pad)), max(0, math.floor(box.y0 - pad))
    x1, y1 = min(width, math.ceil(box.x1 + pad)), min(height, math.ceil(box.y1 + pad))
    if x1 - x0 < 2 or y1 - y0 < 2:
        return np.zeros((side, side), np.float32)
    crop = image[y0:y1, x0:x1].astype(np.float32)
    if crop.ndim == 2:
        crop = crop[:, :, None]
    border = np.concatenate((crop[0], crop[-1], crop[1:-1, 0], crop[1:-1, -1]))
    distance = np.sqrt(((crop - np.median(border, axis=0)) ** 2).sum(axis=2))
    distance /= max(float(distance.max()), MIN_CONTRAST)
    return _square(distance, side)


def _square(values: np.ndarray, side: int) -> np.ndarray:
    """Centred on a square of background, then scaled to `side` (the aspect ratio is kept)."""
    h, w = values.shape
    long = max(h, w)
    square = np.zeros((long, long), np.float32)
    top, left = (long - h) // 2, (long - w) // 2
    square[top : top + h, left : left + w] = values
    interpolation = cv2.INTER_AREA if long > side else cv2.INTER_LINEAR
    return cv2.resize(square, (side, side), interpolation=interpolation)
