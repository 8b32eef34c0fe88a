"""Gradient binarisation: a pixel is an edge where any colour channel jumps to its neighbour."""
from __future__ import annotations

import cv2
import numpy as np


def edge_map(image: np.ndarray, min_step: int) -> np.ndarray:
    """uint8 mask (255 at edges) of an RGB image; `min_step` is the smallest jump in grey levels
    between a pixel's neighbours on either side (an antialiased edge spreads over two pixels)."""
    pixels = np.pad(image.astype(np.int16), ((1, 1), (1, 1), (0, 0)), mode="edge")
    dx = np.abs(pixels[1:-1, 2:] - pixels[1:-1, :-2]).max(axis=2)
    dy = np.abs(pixels[2:, 1:-1] - pixels[:-2, 1:-1]).max(axis=2)
    return ((np.maximum(dx, dy) >= min_step) * 255).astype(np.uint8)


def work_copy(image: np.ndarray, work_width: int) -> tuple[np.ndarray, float]:
    """A copy at most `work_width` pixels wide, and the factor from work pixels back to image pixels."""
    height, width = image.shape[:2]
    if width <= work_width:
        return image, 1.0
    scale = work_width / width
    small = cv2.resize(image, (work_width, max(1, round(height * scale))), interpolation=cv2.INTER_AREA)
    return small, width / work_width
