"""Texture: a photo, a wallpaper, a painting, noise, where almost every pixel steps from its
neighbours. Rendered UI is flat between its outlines (a glyph's antialiasing touches only the
pixels next to its strokes), so a window in which nearly every pixel steps is a picture's inside.

The edges of a picture behind the screen are its detail, not widgets: they are left out of the
edge map, and what is still found on or around it is kept only when it stands out of it as a
widget does, with a crisp, high-contrast outline (an app's icon, a label on a wallpaper)."""

from __future__ import annotations

import cv2
import numpy as np

from ...geometry import Box

FRAMED = 0.6  # share of each side of a box that its outline must run along
GRAIN_STEPS = 8  # a sensor's grain steps by less than this almost everywhere; a photo by every amount
PLAIN_RING = 0.2  # below this share of soft steps around it, a thing sits on a plain (rendered) ground


def grainy(steps: np.ndarray) -> bool:
    """A camera's frame, not a screenshot: sensor grain makes nearly every pixel step by a level or
    two, where a rendered screen has surfaces that do not step at all and a photo on it steps by
    every amount. Its grain would read as texture everywhere, so there is none to look for."""
    counts = np.bincount(np.minimum(steps.ravel(), GRAIN_STEPS + 1), minlength=GRAIN_STEPS + 2) / max(1, steps.size)
    faint = counts[1] + counts[2] > 0.4
    stronger_grain = counts[1 : GRAIN_STEPS + 1].sum() > 0.9  # a noisier sensor: still small steps almost everywhere
    return bool(counts[0] < 0.1 and (faint or stronger_grain))


def busy_share(busy: np.ndarray, window: int) -> np.ndarray:
    """Per pixel, the share of the `window` x `window` pixels around it that are busy (float32, 0..1)."""
    return cv2.blur(busy.astype(np.float32), (window, window), borderType=cv2.BORDER_REFLECT)


def framed(edges: np.ndarray, box: Box, band: int = 2) -> bool:
    """Whether edges run along most of the box's border (a photo or a card with its own outline,
    which the classifier names by itself; a blob of a picture's detail has no such frame)."""
    x0, y0, x1, y1 = _clipped(box, edges.shape)
    if x1 - x0 <= 2 * band or y1 - y0 <= 2 * band:
        return False
    crop = edges[y0:y1, x0:x1] > 0
    ring = np.concatenate(
        [crop[:band].ravel(), crop[-band:].ravel(), crop[band:-band, :band].ravel(), crop[band:-band, -band:].ravel()]
    )
    sides = [crop[:band].any(axis=0).mean(), crop[-band:].any(axis=0).mean()]
    sides += [crop[:, :band].any(axis=1).mean(), crop[:, -band:].any(axis=1).mean()]
    return bool(ring.size and min(sides) >= FRAMED)


def large_regions(mask: np.ndarray, min_side: float) -> np.ndarray:
    """The connected regions of a bool mask whose box is at least `min_side` on each side (a grain
    of shading in a rendered icon is no picture)."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    keep = np.zeros(count, dtype=bool)
    keep[1:] = np.minimum(stats[1:, cv2.CC_STAT_WIDTH], stats[1:, cv2.CC_STAT_HEIGHT]) >= min_side
    return keep[labels]


def backgrounds(mask: np.ndarray, share: float) -> np.ndarray:
    """The connected regions of a bool mask whose box covers at least `share` of the screen: a
    picture behind the screen (a wallpaper, a photo viewer), which no outline holds. A smaller
    picture has its own frame, and the classifier names it from that."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    keep = np.zeros(count, dtype=bool)
    keep[1:] = stats[1:, cv2.CC_STAT_WIDTH] * stats[1:, cv2.CC_STAT_HEIGHT] >= share * mask.size
    return keep[labels]


def holding(mask: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """The connected regions of a bool mask that hold at least one seed pixel."""
    count, labels = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    keep = np.zeros(count, dtype=bool)
    keep[np.unique(labels[seeds & mask])] = True
    keep[0] = False
    return keep[labels]


class TextureContext:
    """Where the pictures of a screen are, and whether a component is a piece of one.

    Pictures are where at least `density` of each window steps. A picture as large as a
    background (its box `background` of the screen or more: a wallpaper, a photo viewer) is a
    `core`, whose edges are dropped; `near`: the looser surroundings of a core (at least `loose`
    of the window, in one region with it), widened by a window, in which a component must stand
    out to count. A smaller picture keeps its edges: it has a frame of its own, and the
    classifier names it from that (or it is set apart on a plain ground, and is one Image)."""

    def __init__(
        self,
        steps: np.ndarray,
        low_step: int,
        min_step: int,
        window: int,
        density: float,
        loose: float,
        min_side: float,
        background: float,
    ):
        share = busy_share(steps >= low_step, window)
        self.steps, self.min_step, self.window, self.reach = steps, min_step, window, max(2, window // 3)
        pictures = large_regions(share >= density, min_side)
        self.core = backgrounds(pictures, background)
        near = holding(large_regions(share >= loose, min_side), self.core)
        if near.any():
            near = cv2.dilate(near.astype(np.uint8), np.ones((window, window), np.uint8)) > 0
        self.near, self.any = near, bool(pictures.any())
        flat = steps < low_step
        self._near, self._pictures = cv2.integral(near.astype(np.uint8)), cv2.integral(pictures.astype(np.uint8))
        self._flat, self._plain = cv2.integral(flat.astype(np.uint8)), cv2.integral((steps < min_step).astype(np.uint8))

    def _share(self, table: np.ndarray, box: Box) -> float:
        x0, y0, x1, y1 = _clipped(box, self.steps.shape)
        area = (x1 - x0) * (y1 - y0)
        return _sum(table, x0, y0, x1, y1) / area if area > 0 else 0.0

    def ring_shading(self, box: Box) -> float:
        """Of the pixels that are no edge in a band around the box (outside it), the share that
        steps softly: a picture's shading, where a rendered page is flat."""
        inner = _clipped(box, self.steps.shape)
        outer = _clipped(
            Box(box.x0 - self.reach, box.y0 - self.reach, box.x1 + self.reach, box.y1 + self.reach), self.steps.shape
        )
        area = (outer[2] - outer[0]) * (outer[3] - outer[1]) - (inner[2] - inner[0]) * (inner[3] - inner[1])
        plain = _sum(self._plain, *outer) - _sum(self._plain, *inner)
        if area <= 0 or plain < 0.25 * area:
            return 0.0
        return 1.0 - (_sum(self._flat, *outer) - _sum(self._flat, *inner)) / plain

    def faint_edges(self, edges: np.ndarray, strong: int, line: int) -> np.ndarray:
        """bool mask of the edges a widget on a picture does not need: the picture's inside, and
        around it whatever steps less than `strong` (a petal's rim against a leaf, where an icon's
        tile against the photo steps far more), so that a widget's outline stays apart from the
        picture's detail; but a faint straight run at least `line` long is a panel's or a card's
        outline seen through, and stays."""
        faint = self.near & (self.steps < strong) & (edges > 0)
        kept = faint.astype(np.uint8)
        runs = cv2.morphologyEx(kept, cv2.MORPH_OPEN, np.ones((1, line), np.uint8))
        runs |= cv2.morphologyEx(kept, cv2.MORPH_OPEN, np.ones((line, 1), np.uint8))
        return self.core | (faint & (runs == 0))

    def set_apart(self, box: Box, max_area: float) -> bool:
        """A picture (or an avatar, a thumbnail) set on the page: mostly textured inside, on a
        plain ground (a wallpaper's piece between two cards is textured around too)."""
        return box.area <= max_area and self._share(self._pictures, box) >= 0.5 and self.ring_shading(box) < PLAIN_RING

    def contrast(self, box: Box) -> float:
        """The median step of the box's edge pixels: a widget's outline steps far more than the
        detail of a picture around it."""
        x0, y0, x1, y1 = _clipped(box, self.steps.shape)
        crop = self.steps[y0:y1, x0:x1]
        ink = crop[crop >= self.min_step]
        return float(np.median(ink)) if ink.size else 0.0

    def is_piece(self, box: Box, min_contrast: float, min_side: float) -> bool:
        """A component on or around a picture that is the picture's own detail: picture all around
        it, and too small for a widget or not standing out of it."""
        if not self.any or self._share(self._near, box) < 0.5 or self.ring_shading(box) < PLAIN_RING:
            return False
        return max(box.width, box.height) < min_side or self.contrast(box) < min_contrast


def _sum(table: np.ndarray, x0: int, y0: int, x1: int, y1: int) -> float:
    return float(table[y1, x1] - table[y0, x1] - table[y1, x0] + table[y0, x0])


def _clipped(box: Box, shape: tuple[int, ...]) -> tuple[int, int, int, int]:
    height, width = shape[:2]
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    return max(0, min(width, x0)), max(0, min(height, y0)), max(0, min(width, x1)), max(0, min(height, y1))
