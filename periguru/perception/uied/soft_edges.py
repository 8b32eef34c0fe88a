"""Outlines too soft for the edge map: a card, a picture or a text field whose border differs from
the page by a few grey levels, spread by a camera's blur over several pixels, so that no two
neighbouring pixels step `min_step` apart. Measured over a wider stencil the step shows again; only
large closed rectangles found that way are kept, and given to the edge map as an outline."""

from __future__ import annotations

import cv2
import numpy as np

from ...geometry import Box
from .components import Component, components
from .shape import fill_ratio


def wide_edge_map(image: np.ndarray, min_step: int, reach: int) -> np.ndarray:
    """Like edge_map, but comparing pixels `reach` apart on either side."""
    pixels = np.pad(image.astype(np.int16), ((reach, reach), (reach, reach), (0, 0)), mode="edge")
    inner = slice(reach, -reach)
    dx = np.abs(pixels[inner, 2 * reach :] - pixels[inner, : -2 * reach]).max(axis=2)
    dy = np.abs(pixels[2 * reach :, inner] - pixels[: -2 * reach, inner]).max(axis=2)
    return ((np.maximum(dx, dy) >= min_step) * 255).astype(np.uint8)


def soft_outlines(
    image: np.ndarray,
    min_step: int,
    reach: int,
    min_long: float,
    min_short: float,
    known: list[Component],
    screen_share_max: float,
) -> list[Box]:
    """Boxes of large, closed, filled outlines seen only over the wide stencil, none of them already
    a component of the edge map."""
    wide = wide_edge_map(image, min_step, reach)
    height, width = image.shape[:2]
    found = []
    for comp in components(wide, min_long):
        box = comp.box
        if min(box.width, box.height) < min_short or box.area > screen_share_max * width * height:
            continue
        if box.width >= 0.98 * width or any(box.iou(k.box) >= 0.6 for k in known):
            continue
        if fill_ratio(wide, box) < 0.9:
            continue
        # the wide stencil doubles a border into a band `reach` deep: the outline is the band's middle
        found.append(Box(box.x0 + reach, box.y0 + reach, box.x1 - reach, box.y1 - reach))
    return found


def with_outlines(edges: np.ndarray, boxes: list[Box]) -> np.ndarray:
    out = edges.copy()
    for box in boxes:
        x0, y0, x1, y1 = (int(v) for v in box.rounded())
        cv2.rectangle(out, (x0, y0), (x1 - 1, y1 - 1), 255, thickness=1)
    return out
