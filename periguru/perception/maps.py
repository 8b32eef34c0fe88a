"""A map on the screen is one picture, not the place names and markers drawn in it.

OCR reads a map's street and place names as text and the detector boxes its markers as icons, where
a person sees one Image. A map is recognised by what it is made of: many short labels scattered with
no shared margin or row, over flat fills crossed by thin lines at every angle (roads, coasts), inside
a rectangle whose sides are straight steps (or the screen's edges). Controls laid over it stay: a
text field, and icons or buttons along its left or right side (zoom, layers, locate)."""

from __future__ import annotations

import cv2
import numpy as np

from ..elements import Element
from ..geometry import Box

TEXT_CLASSES = ("Text", "TextButton")
MAX_WORDS_PER_LABEL = 3
MIN_LABELS = 6
MIN_PIECE_LABELS = 3
MAX_ALIGNED_SHARE = 0.5
ALIGN_TOLERANCE = 0.15  # of a label's height
ALIGN_REACH = 5  # label heights: how far apart aligned neighbours may be
LINK_GAP = 0.2  # of the screen's width: labels closer than this belong to one cluster
PIECE_GAP = 0.3  # of the screen's width: map-like clusters closer than this are one map
SIDE_SEARCH = 0.25  # of the screen's width: how far a side may move out to a straight step
MIN_STEP_COVER = 0.8
STEP_LEVELS = 5
MIN_AREA_SHARE = 0.12  # of the screen
GRID_PICTURE = 0.03  # of the region: a picture this large inside it is one of a grid's
GRID_CLASSES = ("Image", "Block")
MIN_FLAT_SHARE = 0.1
EDGE_STRENGTH = 40.0
RING = 0.8  # of a label's height: the ring around it searched for lines
MIN_RING_EDGES = 0.02
MIN_EDGE_SHARE = 0.03
MIN_OBLIQUE_SHARE = 0.45
CONTROL_BAND = 0.18  # of the map's width: icons this close to its left or right side may be controls on it
TILE_LEVELS = 8
MIN_TILE_SHARE = 0.45  # of a control's box in its own flat colour
KEPT_CLASSES = ("EditText",)
CONTROL_CLASSES = ("Icon", "Button", "ImageButton", "Switch", "CheckBox")


def map_pictures(image: np.ndarray, elements: list[Element], size: tuple[int, int], top: float) -> list[Element]:
    """The elements with every map below `top` made one Image and what was drawn in it dropped."""
    labels = [e for e in elements if _is_label(e) and e.box.y0 >= top]
    if len(labels) < MIN_LABELS:
        return elements
    gray = cv2.cvtColor(image[..., :3], cv2.COLOR_RGB2GRAY) if image.ndim == 3 else image
    seeds = [e for e in labels if _on_lines(gray, e.box, labels)]
    if len(seeds) < MIN_LABELS:
        return elements
    pieces = []  # clusters of labels on a map-like texture; one map's labels may part over water
    for cluster in (c for c in _clusters(seeds, size[0], LINK_GAP) if len(c) >= MIN_PIECE_LABELS):
        region = _snapped(image, Box.union_all(e.box for e in cluster), size, top)
        if _looks_like_a_map(gray, region, [e.box for e in _inside(elements, region)]):
            pieces.append(cluster)
    for piece in _clusters([e for p in pieces for e in p], size[0], PIECE_GAP):
        if len(piece) < MIN_LABELS or _aligned_share(piece, size[0]) > MAX_ALIGNED_SHARE:
            continue
        region = _snapped(image, Box.union_all(e.box for e in piece), size, top)
        if region.area < MIN_AREA_SHARE * size[0] * size[1] or _holds_pictures(elements, region):
            continue
        ground = _mode(image, region)
        drawn = [e for e in _inside(elements, region) if not _laid_over(image, e, region, ground)]
        elements = [e for e in elements if not any(e is d for d in drawn) and not _same_picture(e, region)]
        elements.append(Element(0, "Image", region, source="maps"))
    return elements


def _inside(elements: list[Element], region: Box) -> list[Element]:
    return [e for e in elements if region.ioa(e.box) >= 0.6 and e.box.area < 0.5 * region.area]


def _holds_pictures(elements: list[Element], region: Box) -> bool:
    """Pictures or cards boxed one by one inside it: a grid of covers or photos, not one map."""
    pictures = [
        e for e in _inside(elements, region) if e.cls in GRID_CLASSES and e.box.area >= GRID_PICTURE * region.area
    ]
    return len(pictures) >= 2


def _on_lines(gray: np.ndarray, box: Box, labels: list[Element]) -> bool:
    """Lines drawn around the label (streets, coasts), not a flat bar or page."""
    margin = int(RING * box.height)
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    ox, oy = max(0, x0 - margin), max(0, y0 - margin)
    ring = gray[oy : y1 + margin, ox : x1 + margin].astype(np.float32)
    free = np.ones(ring.shape, bool)
    for other in labels:
        pad = int(0.25 * other.box.height)
        bx0, by0, bx1, by1 = (int(v) for v in other.box.rounded())
        free[max(0, by0 - pad - oy) : max(0, by1 + pad - oy), max(0, bx0 - pad - ox) : max(0, bx1 + pad - ox)] = False
    if ring.size == 0 or not free.any():
        return False
    strength = np.hypot(cv2.Sobel(ring, cv2.CV_32F, 1, 0, ksize=3), cv2.Sobel(ring, cv2.CV_32F, 0, 1, ksize=3))
    return float(np.mean(strength[free] > EDGE_STRENGTH)) >= MIN_RING_EDGES


def _is_label(element: Element) -> bool:
    text = element.text.strip()
    return element.cls in TEXT_CLASSES and bool(text) and len(text.split()) <= MAX_WORDS_PER_LABEL


def _clusters(labels: list[Element], width: int, share: float) -> list[list[Element]]:
    """Single-linkage groups of labels whose boxes are nearer than `share` of the width."""
    gap = share * width
    groups: list[list[Element]] = []
    for label in sorted(labels, key=lambda e: (e.box.y0, e.box.x0)):
        near = [g for g in groups if any(_box_gap(label.box, other.box) < gap for other in g)]
        merged = [label] + [e for g in near for e in g]
        groups = [g for g in groups if not any(g is n for n in near)] + [merged]
    return groups


def _box_gap(a: Box, b: Box) -> float:
    dx = max(0.0, max(a.x0, b.x0) - min(a.x1, b.x1))
    dy = max(0.0, max(a.y0, b.y0) - min(a.y1, b.y1))
    return max(dx, dy)


def _aligned_share(cluster: list[Element], width: int) -> float:
    """How many labels share a row, a left edge, a centre or a right edge with two others: a list's
    or a form's do; a map's only by chance (labels cut by the screen's sides share that side)."""
    aligned = 0
    for label in cluster:
        box, tol, reach = label.box, max(2.0, ALIGN_TOLERANCE * label.box.height), ALIGN_REACH * label.box.height
        others = [e.box for e in cluster if e is not label]
        row = [o for o in others if abs(o.center.y - box.center.y) < tol and 0.75 < o.height / box.height < 1.33]
        column = [o for o in others if abs(o.center.y - box.center.y) < reach]
        counts = (
            sum(abs(o.center.x - box.center.x) < reach for o in row),
            sum(abs(o.x0 - box.x0) < tol for o in column) if box.x0 > tol else 0,
            sum(abs(o.center.x - box.center.x) < tol for o in column),
            sum(abs(o.x1 - box.x1) < tol for o in column) if box.x1 < width - tol else 0,
        )
        aligned += max(counts) >= 2
    return aligned / len(cluster)


def _snapped(image: np.ndarray, box: Box, size: tuple[int, int], top: float) -> Box:
    """The labels' box moved side by side onto the nearest straight step of the picture (or the
    screen's edge), within SIDE_SEARCH of the width."""
    width, height = size
    reach = int(SIDE_SEARCH * width)
    colour = image.astype(np.int16) if image.ndim == 3 else image.astype(np.int16)[..., None]
    x0, y0, x1, y1 = (int(round(v)) for v in box.rounded())
    x0, x1 = max(0, x0), min(width, x1)
    y0, y1 = max(int(top), y0), min(height, y1)

    def step(index: int, axis: int, lo: int, hi: int) -> float:
        """Share of the span [lo, hi) that changes between line index-1 and line index."""
        if axis == 0:
            a, b = colour[index - 1, lo:hi], colour[index, lo:hi]
        else:
            a, b = colour[lo:hi, index - 1], colour[lo:hi, index]
        return float(np.mean(np.abs(a - b).max(axis=-1) > STEP_LEVELS)) if hi > lo else 0.0

    inner = (max(0, (y1 - y0) // 4), max(0, (x1 - x0) // 4))  # how far inside a side its step may lie

    def side(start: int, axis: int, lo: int, hi: int, bound: int, outward: int) -> int:
        """The nearest step scanning outward from a little inside `start`, else `bound` (the
        area's edge) when that is within reach."""
        first = start - outward * min(reach // 4, inner[axis])
        for i in range(first, start + outward * reach, outward):
            if (i - bound) * outward >= 0 or not 1 <= i < colour.shape[axis]:
                break
            if step(i, axis, lo, hi) >= MIN_STEP_COVER:
                return i
        return bound if abs(bound - start) <= reach else start

    return Box(
        side(x0, 1, y0, y1, 0, -1),
        side(y0, 0, x0, x1, int(top), -1),
        side(x1, 1, y0, y1, width, 1),
        side(y1, 0, x0, x1, height, 1),
    )


def _looks_like_a_map(gray: np.ndarray, region: Box, drawn: list[Box]) -> bool:
    """Flat fills crossed by thin lines at every angle, once the labels and markers are masked out."""
    x0, y0, x1, y1 = (int(v) for v in region.rounded())
    patch = gray[y0:y1, x0:x1]
    if patch.size == 0:
        return False
    free = np.ones(patch.shape, bool)
    for box in drawn:
        bx0, by0, bx1, by1 = (int(v) for v in box.rounded())
        free[max(0, by0 - y0 - 2) : by1 - y0 + 2, max(0, bx0 - x0 - 2) : bx1 - x0 + 2] = False
    if free.mean() < 0.3:
        return False
    blurred = cv2.blur(patch.astype(np.float32), (5, 5))
    spread = cv2.blur(patch.astype(np.float32) ** 2, (5, 5)) - blurred**2
    flat = float(np.mean(spread[free] < 16.0))
    gx = cv2.Sobel(patch, cv2.CV_32F, 1, 0, ksize=3)
    gy = cv2.Sobel(patch, cv2.CV_32F, 0, 1, ksize=3)
    strength = np.hypot(gx, gy)
    edges = (strength > 40.0) & free
    edge_share = float(edges.mean())
    if edge_share < MIN_EDGE_SHARE or flat < MIN_FLAT_SHARE:
        return False
    angle = np.degrees(np.arctan2(gy[edges], gx[edges])) % 90.0
    oblique = float(np.mean((angle > 20.0) & (angle < 70.0)))
    return oblique >= MIN_OBLIQUE_SHARE


def _laid_over(image: np.ndarray, element: Element, region: Box, ground: np.ndarray) -> bool:
    """A text field anywhere, or a control along the map's left or right side: a flat tile (a zoom
    button, a FAB) in another colour than the map's ground."""
    if element.cls in KEPT_CLASSES:
        return True
    band = CONTROL_BAND * region.width
    if element.cls not in CONTROL_CLASSES or band <= element.box.x0 - region.x0 and band <= region.x1 - element.box.x1:
        return False
    x0, y0, x1, y1 = (int(v) for v in element.box.rounded())
    tile = image[y0:y1, x0:x1].reshape(-1, image.shape[-1]).astype(np.int16) if image.ndim == 3 else None
    if tile is None or len(tile) == 0:
        return False
    colour = _mode(image, element.box)
    share = float(np.mean(np.abs(tile - colour).max(axis=1) <= TILE_LEVELS))
    return share >= MIN_TILE_SHARE and int(np.abs(colour - ground).max()) > TILE_LEVELS * 2


def _mode(image: np.ndarray, box: Box) -> np.ndarray:
    """The commonest colour in the box (to 8 levels)."""
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    pixels = image[y0:y1, x0:x1].reshape(-1, image.shape[-1] if image.ndim == 3 else 1).astype(np.int32) // 8
    keys = pixels[:, 0] * 1024 + pixels[:, 1 % pixels.shape[1]] * 32 + pixels[:, 2 % pixels.shape[1]]
    key = int(np.bincount(keys).argmax()) if len(keys) else 0
    colour = np.array([key // 1024, key // 32 % 32, key % 32]) * 8 + 4
    return colour[: pixels.shape[1]]


def _same_picture(element: Element, region: Box) -> bool:
    """A picture the detector found for (most of) the map itself."""
    return element.cls in ("Image", "Icon") and element.box.iou(region) > 0.5
