"""Gradient binarisation: a pixel is an edge where any colour channel jumps to its neighbour."""

from __future__ import annotations

import cv2
import numpy as np


def step_map(image: np.ndarray) -> np.ndarray:
    """Per pixel of an RGB image, the largest jump in grey levels (any channel) between its
    neighbours on either side, across or down (an antialiased edge spreads over two pixels)."""
    pixels = np.pad(image.astype(np.int16), ((1, 1), (1, 1), (0, 0)), mode="edge")
    dx = np.abs(pixels[1:-1, 2:] - pixels[1:-1, :-2]).max(axis=2)
    dy = np.abs(pixels[2:, 1:-1] - pixels[:-2, 1:-1]).max(axis=2)
    return np.maximum(dx, dy)


def edge_map(image: np.ndarray, min_step: int, steps: np.ndarray | None = None) -> np.ndarray:
    """uint8 mask (255 at edges) of an RGB image: where a pixel's neighbours step at least `min_step`."""
    steps = step_map(image) if steps is None else steps
    return ((steps >= min_step) * 255).astype(np.uint8)


def work_copy(image: np.ndarray, work_width: int) -> tuple[np.ndarray, float]:
    """A copy at most `work_width` pixels wide, and the factor from work pixels back to image pixels."""
    height, width = image.shape[:2]
    if width <= work_width:
        return image, 1.0
    scale = work_width / width
    small = cv2.resize(image, (work_width, max(1, round(height * scale))), interpolation=cv2.INTER_AREA)
    return small, width / work_width


def bar_tops(image: np.ndarray, depth: int) -> list[int]:
    """Rows where a bar or a keyboard begins: from there down, `depth` rows of one flat colour
    across the whole width, a colour other than the page's and than that of the screen's sides
    just above (which the rows between a keyboard's keys share)."""
    pixels = image.astype(np.int16)
    middle = np.median(pixels[:, ::16], axis=1)
    flat = (np.abs(pixels[:, ::4] - middle[:, None, :]).max(axis=2) <= 2).mean(axis=1) >= 0.97
    colours, counts = np.unique(np.round(middle[flat]).astype(np.int16), axis=0, return_counts=True)
    if not len(colours) or len(flat) <= depth + 3:
        return []
    page = colours[int(np.argmax(counts))]

    def other(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.abs(a - b).max(axis=-1) > 3

    ys = np.arange(3, len(flat) - depth)
    sides = np.minimum(other(pixels[ys - 3, 0], middle[ys]), other(pixels[ys - 3, -1], middle[ys]))
    start = flat[ys] & other(middle[ys], page) & ~(flat[ys - 1] & ~other(middle[ys - 1], middle[ys])) & sides
    tops = []
    for y in ys[start]:
        if all(flat[y + k] and not other(middle[y + k], middle[y]) for k in range(1, depth)):
            tops.append(int(y))
    return tops


def without_bar_tops(edges: np.ndarray, image: np.ndarray, depth: int) -> np.ndarray:
    """The edge map less the edges along the top of a bar or a keyboard: what the bar cuts off (the
    cards of a grid scrolled under it) then stays apart instead of joining along that line."""
    tops = bar_tops(image, depth)
    if not tops:
        return edges
    out = edges.copy()
    for y in tops:  # only where the page meets the bar: what the bar cuts keeps its outline
        page = np.abs(image[y - 3].astype(np.int16) - image[y - 3, 0]).max(axis=1) <= 3
        out[max(0, y - 2) : y + 1, page] = 0
    return out
