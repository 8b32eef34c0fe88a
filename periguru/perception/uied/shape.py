"""Shape and texture of a component: how much of its box its outline encloses (~1 for a button,
0.79 for a circle, low for text), whether it is a one-colour glyph, whether it is shaded like a picture."""

from __future__ import annotations

import cv2
import numpy as np

from ...geometry import Box


def fill_ratio(edges: np.ndarray, box: Box) -> float:
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    crop = edges[y0:y1, x0:x1]
    if crop.size == 0:
        return 0.0
    contours, _ = cv2.findContours(crop, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    filled = np.zeros_like(crop)
    cv2.drawContours(filled, contours, -1, 255, thickness=cv2.FILLED)
    return float(np.count_nonzero(filled)) / crop.size


def glyph_like(image: np.ndarray, box: Box, step: int = 40) -> bool:
    """One colour of ink over a plain background, covering part of the box: an icon glyph."""
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    crop = image[y0:y1, x0:x1].astype(np.int16)
    if crop.shape[0] < 3 or crop.shape[1] < 3:
        return False
    border = np.concatenate([crop[0], crop[-1], crop[:, 0], crop[:, -1]])
    background = np.median(border, axis=0)
    if np.mean(np.abs(border - background).max(axis=1) > step) > 0.2:
        return False
    ink = np.abs(crop - background).max(axis=2) > step
    share = float(ink.mean())
    if not 0.08 <= share <= 0.7:
        return False
    pixels = crop[ink]
    solid = np.abs(pixels - np.median(pixels, axis=0)).max(axis=1) <= step
    return float(solid.mean()) >= 0.85


def shading_share(image: np.ndarray, edges: np.ndarray, box: Box, min_step: int) -> float:
    """Share of a box's flat-looking pixels that change softly (1 to `min_step` grey levels):
    pictures are shaded, rendered UI surfaces are flat."""
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    crop = image[y0:y1, x0:x1].astype(np.int16)
    if crop.shape[0] < 5 or crop.shape[1] < 5:
        return 0.0
    dx = np.abs(crop[1:-1, 2:] - crop[1:-1, :-2]).max(axis=2)
    dy = np.abs(crop[2:, 1:-1] - crop[:-2, 1:-1]).max(axis=2)
    step = np.maximum(dx, dy)
    near_edge = cv2.dilate(edges[y0:y1, x0:x1], np.ones((5, 5), np.uint8))[1:-1, 1:-1] > 0
    flat = ~near_edge
    if not flat.any():
        return 0.0
    return float(np.mean((step[flat] >= 1) & (step[flat] < min_step)))


def peak_step(image: np.ndarray, box: Box) -> int:
    """The largest jump in grey levels between a pixel's neighbours inside the box (the edge map's
    measure): a rendered glyph's ink against its background, or a grain of noise's faint one."""
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    crop = image[max(0, y0 - 1) : y1 + 1, max(0, x0 - 1) : x1 + 1].astype(np.int16)
    if crop.shape[0] < 3 or crop.shape[1] < 3:
        return 0
    dx = np.abs(crop[1:-1, 2:] - crop[1:-1, :-2]).max()
    dy = np.abs(crop[2:, 1:-1] - crop[:-2, 1:-1]).max()
    return int(max(dx, dy))


def filled(image: np.ndarray, box: Box, step: int = 30) -> bool:
    """Whether a shape is a filled tile: just inside its border its colour differs from the ground
    just outside it (an outlined square is the ground's colour inside its line)."""
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    height, width = image.shape[:2]
    inset = max(3, round(0.08 * min(x1 - x0, y1 - y0)))
    if x1 - x0 <= 2 * inset + 2 or y1 - y0 <= 2 * inset + 2 or x0 < 2 or y0 < 2 or x1 > width - 2 or y1 > height - 2:
        return False
    pixels = image.astype(np.int16)
    inside = np.concatenate(
        [pixels[y0 + inset, x0 + inset : x1 - inset], pixels[y1 - 1 - inset, x0 + inset : x1 - inset]]
    )
    outside = np.concatenate([pixels[y0 - 2, x0:x1], pixels[y1 + 1, x0:x1]])
    return bool(np.abs(np.median(inside, axis=0) - np.median(outside, axis=0)).max() > step)
