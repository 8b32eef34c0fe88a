"""Boxes as a detector draws them around a glyph: the glyph's own square, or the square around its
ink grown by a margin (as `uied` does), a little off centre and a little too big or small."""

from __future__ import annotations

import random

import numpy as np

from ...geometry import Box
from ...perception.icon_boxes import icon_box

INK_SHARE = 0.35  # of the largest colour distance in the box: what counts as ink


def ink_box(image: np.ndarray, box: Box) -> Box | None:
    """The bounding box of the pixels inside `box` that differ from its border's colour."""
    x0, y0, x1, y1 = (int(v) for v in box.clipped(image.shape[1], image.shape[0]).rounded())
    if x1 - x0 < 3 or y1 - y0 < 3:
        return None
    crop = image[y0:y1, x0:x1].astype(np.float32)
    border = np.concatenate((crop[0], crop[-1], crop[1:-1, 0], crop[1:-1, -1]))
    distance = np.sqrt(((crop - np.median(border, axis=0)) ** 2).sum(axis=2))
    if distance.max() < 30:
        return None
    ys, xs = np.nonzero(distance >= INK_SHARE * distance.max())
    return Box(x0 + xs.min(), y0 + ys.min(), x0 + xs.max() + 1, y0 + ys.max() + 1)


def detector_like(rng: random.Random, glyph: Box, ink: Box | None) -> Box:
    base = icon_box(ink, rng.uniform(0.0, 0.2)) if ink is not None and rng.random() < 0.5 else glyph
    side = max(base.width, base.height)
    w = base.width * rng.uniform(0.85, 1.2)
    h = base.height * rng.uniform(0.85, 1.2) if rng.random() < 0.3 else w * base.height / max(base.width, 1e-6)
    cx = base.center.x + rng.uniform(-0.08, 0.08) * side
    cy = base.center.y + rng.uniform(-0.08, 0.08) * side
    return Box(cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
