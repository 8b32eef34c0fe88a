"""The detector's view of a screen: scaled to fit its input, padded at the right and bottom."""

from __future__ import annotations

import cv2
import numpy as np

PAD_VALUE = 114


def letterbox(image: np.ndarray, size: tuple[int, int]) -> tuple[np.ndarray, float]:
    """(the image fitted into `size` (width, height), the scale applied to it)."""
    width, height = size
    scale = min(width / image.shape[1], height / image.shape[0])
    w, h = max(1, round(image.shape[1] * scale)), max(1, round(image.shape[0] * scale))
    out = np.full((height, width, 3), PAD_VALUE, np.uint8)
    out[:h, :w] = cv2.resize(image, (w, h), interpolation=cv2.INTER_AREA)
    return out, scale


def centred_letterbox(image: np.ndarray, size: tuple[int, int]) -> tuple[np.ndarray, float, tuple[int, int]]:
    """As ultralytics predicts: the image fitted into `size` with the padding split between both sides;
    (the fitted image, the scale, the (x, y) offset of the image in it)."""
    width, height = size
    scale = min(width / image.shape[1], height / image.shape[0])
    w, h = max(1, round(image.shape[1] * scale)), max(1, round(image.shape[0] * scale))
    dx, dy = (width - w) // 2, (height - h) // 2
    out = np.full((height, width, 3), PAD_VALUE, np.uint8)
    out[dy : dy + h, dx : dx + w] = cv2.resize(image, (w, h), interpolation=cv2.INTER_LINEAR)
    return out, scale, (dx, dy)
