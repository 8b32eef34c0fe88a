"""Controls laid over a picture: a floating action button over a picture's corner, a heart on a
product's photo. Their outline touches the picture's, so the edge map joins them into the picture's
one Image; here a compact, flat (one-colour, opaque) tile that holds a centred glyph and differs
from the picture around it becomes its own element again, and the Image keeps the picture's box.

Sizes are shares of the screen width; colours are grey levels of the full-resolution image."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from ...elements import Element
from ...geometry import Box
from ..icon_boxes import ICON_PAD, icon_box


@dataclass(frozen=True)
class OverlayRules:
    min_side: float = 0.035  # the smallest tile side (a heart's disc is ~0.09 of the width)
    max_side: float = 0.16  # the largest: larger flat tiles are the picture's own shapes or cards
    max_aspect: float = 1.6  # square-ish: an icon's tile (a FAB, a disc)
    flat_step: int = 4  # a tile's pixels step at most this much to their neighbours (after a light blur)
    uniform: float = 6.0  # ... and stay this close to the tile's colour (std, grey levels)
    tile_fill: float = 0.7  # the tile (its holes filled) covers this share of its box (a disc 0.785)
    ink_share: tuple[float, float] = (0.02, 0.45)  # the glyph's share of the tile
    ink_span: tuple[float, float] = (0.2, 0.8)  # the glyph's box side, of the tile's side
    ink_centred: float = 0.15  # the glyph's centre lies this near the tile's (of its side)
    ink_contrast: int = 30  # the glyph differs this much from its tile
    ink_whole: float = 0.6  # its largest piece holds this share of its ink: one symbol, not a face's features
    ink_solid: float = 0.7  # ... and fills at most this share of its box: strokes, not a letter O's counter
    # a tile this full (a card with exact edges), this large (a FAB: 56 dp) or whose glyph spans at
    # most card_span of it is the element; else the tile is the glyph's backdrop (an icon button's
    # disc, 40-48 dp) and the glyph the icon
    card_fill: float = 0.88
    card_side: float = 0.12
    card_span: float = 0.4
    apart: int = 15  # the tile differs this much from the picture around it
    whole: float = 0.7  # a tile this much of the Image's box (IoU) is all the Image is


def split_overlays(found: list[Element], image: np.ndarray, rules: OverlayRules = OverlayRules()) -> list[Element]:
    """`found` with each control found on an Image's picture added as an Icon, and that Image's box
    shrunk back onto the picture where the control stuck out of it (an Image that is only such a
    control becomes its Icon)."""
    others = [e.box for e in found if e.cls != "Image"]
    added: list[Element] = []
    for element in found:
        if element.cls != "Image":
            continue
        tiles = [t for t in overlay_tiles(image, element.box, rules) if not any(t.icon.iou(b) >= 0.5 for b in others)]
        if not tiles:
            continue
        whole = next((t for t in tiles if t.tile.iou(element.box) >= rules.whole), None)
        if whole is not None:  # no picture under it: the control alone, its shading the camera's
            element.cls, element.box = "Icon", whole.icon
            continue
        element.box = picture_box(image, element.box, [t.tile for t in tiles], rules)
        added.extend(Element(0, "Icon", t.icon, source="uied") for t in tiles)
    return found + added


def _smoothed(crop: np.ndarray) -> np.ndarray:
    return cv2.GaussianBlur(np.ascontiguousarray(crop), (3, 3), 0)


def _steps(pixels: np.ndarray) -> np.ndarray:
    """Per pixel, the largest grey-level step to a 4-neighbour, over the colour channels (uint8)."""
    channels = cv2.split(pixels) if pixels.ndim == 3 else [pixels]
    dx = np.zeros(pixels.shape[:2], np.uint8)
    dy = np.zeros(pixels.shape[:2], np.uint8)
    for c in channels:
        cv2.max(dx[:, 1:], cv2.absdiff(c[:, 1:], c[:, :-1]), dst=dx[:, 1:])
        cv2.max(dy[1:], cv2.absdiff(c[1:], c[:-1]), dst=dy[1:])
    step = cv2.max(dx, dy)
    cv2.max(step[:, :-1], dx[:, 1:], dst=step[:, :-1])  # the step to the right neighbour too
    cv2.max(step[:-1], dy[1:], dst=step[:-1])  # and to the one below
    return step


def _crop(image: np.ndarray, box: Box) -> tuple[np.ndarray, int, int]:
    x0, y0, x1, y1 = (int(v) for v in box.rounded())
    x0, y0 = max(0, x0), max(0, y0)
    return image[y0:y1, x0:x1], x0, y0


@dataclass(frozen=True)
class Overlay:
    tile: Box  # the flat tile, in image coordinates
    icon: Box  # the element: the tile when it is a card, else its glyph's icon box


def overlay_tiles(image: np.ndarray, box: Box, rules: OverlayRules = OverlayRules()) -> list[Overlay]:
    """The glyph-holding flat tiles inside `box`."""
    crop, ox, oy = _crop(image, box)
    width = float(image.shape[1])
    least, most = rules.min_side * width, rules.max_side * width
    if min(crop.shape[:2]) < least:
        return []
    smooth = _smoothed(crop)
    flat = (_steps(smooth) <= rules.flat_step).astype(np.uint8)
    pixels = smooth.astype(np.int16)
    count, labels, stats, _ = cv2.connectedComponentsWithStats(flat, connectivity=4)
    tiles = []
    for i in range(1, count):
        x, y, w, h, area = (int(v) for v in stats[i])
        if not (least <= max(w, h) <= most and max(w, h) <= rules.max_aspect * min(w, h)):
            continue
        region = (labels[y : y + h, x : x + w] == i).astype(np.uint8)
        tile = _holes_filled(region)
        if tile.sum() < rules.tile_fill * w * h:
            continue
        local = pixels[y : y + h, x : x + w]
        colour = np.median(local[region > 0], axis=0)
        if np.abs(local[region > 0] - colour).max(axis=1).std() > rules.uniform:
            continue
        found = _glyph(local, region, tile, colour, rules)
        if found is None:
            continue
        glyph, ink = found
        around = _ring(pixels, (x, y, w, h), tile)
        if not _apart(around, colour, rules.apart) or not _apart(around, ink, rules.apart):
            continue  # a patch of the picture, or a ring (a letter O) the picture shows through
        pad = max(1.0, 0.002 * width)
        card = Box(ox + x - pad, oy + y - pad, ox + x + w + pad, oy + y + h + pad).clipped(
            image.shape[1], image.shape[0]
        )
        large = max(w, h) >= rules.card_side * width
        if large or tile.sum() >= rules.card_fill * w * h or max(glyph.width / w, glyph.height / h) <= rules.card_span:
            tiles.append(Overlay(card, card))
        else:
            tiles.append(Overlay(card, icon_box(glyph.shifted(ox + x, oy + y), ICON_PAD)))
    return tiles


def _holes_filled(region: np.ndarray) -> np.ndarray:
    contours, _ = cv2.findContours(region, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    tile = np.zeros_like(region)
    cv2.drawContours(tile, contours, -1, 1, thickness=cv2.FILLED)
    return tile


def _glyph(
    local: np.ndarray, region: np.ndarray, tile: np.ndarray, colour: np.ndarray, rules: OverlayRules
) -> tuple[Box, np.ndarray] | None:
    """The box (tile coordinates) and colour of the one centred glyph of another colour that the
    tile's holes make; None when they make none (a picture's own shape, a face with its features)."""
    h, w = tile.shape
    rim = max(2, round(0.08 * min(w, h)))  # dents of the outline (blur, a shadow) are no glyph
    inner = cv2.erode(tile, np.ones((2 * rim + 1, 2 * rim + 1), np.uint8)) > 0
    holes = inner & (region == 0)
    ink = (holes & (np.abs(local - colour).max(axis=2) >= rules.ink_contrast)).astype(np.uint8)
    total = int(ink.sum())
    if not rules.ink_share[0] <= total / max(1, tile.sum()) <= rules.ink_share[1]:
        return None
    count, _, stats, _ = cv2.connectedComponentsWithStats(ink, connectivity=8)
    if count < 2:
        return None
    if stats[1:count, cv2.CC_STAT_AREA].max() < rules.ink_whole * total:
        return None
    ys, xs = np.nonzero(ink)
    glyph = Box(float(xs.min()), float(ys.min()), float(xs.max() + 1), float(ys.max() + 1))
    if total > rules.ink_solid * glyph.area:
        return None
    low, high = rules.ink_span
    if not (low <= max(glyph.width / w, glyph.height / h) and glyph.width <= high * w and glyph.height <= high * h):
        return None
    centred = (
        abs(glyph.center.x - w / 2) <= rules.ink_centred * w and abs(glyph.center.y - h / 2) <= rules.ink_centred * h
    )
    return (glyph, np.median(local[ink > 0], axis=0)) if centred else None


def _ring(pixels: np.ndarray, rect: tuple[int, int, int, int], tile: np.ndarray) -> np.ndarray:
    """The colours just around the tile (inside the picture's box)."""
    x, y, w, h = rect
    grown = np.zeros(pixels.shape[:2], np.uint8)
    grown[y : y + h, x : x + w] = tile
    reach = max(2, round(0.06 * max(w, h)))
    ring = cv2.dilate(grown, np.ones((2 * reach + 1, 2 * reach + 1), np.uint8)) > 0
    ring &= ~(cv2.dilate(grown, np.ones((3, 3), np.uint8)) > 0)
    return pixels[ring]


def _apart(around: np.ndarray, colour: np.ndarray, step: int) -> bool:
    """Most of the colours around differ from `colour`."""
    return around.size > 0 and float(np.mean(np.abs(around - colour).max(axis=1) >= step)) >= 0.6


def picture_box(image: np.ndarray, box: Box, tiles: list[Box], rules: OverlayRules = OverlayRules()) -> Box:
    """The Image's box with each side a tile reached moved in onto the rest of the picture's outline."""
    crop, ox, oy = _crop(image, box)
    width = float(image.shape[1])
    busy = _steps(_smoothed(crop)) > rules.flat_step
    margin = 0.015 * width
    reached = {"x0": False, "y0": False, "x1": False, "y1": False}
    for t in tiles:
        x0, y0 = max(0, round(t.x0 - margin - ox)), max(0, round(t.y0 - margin - oy))
        x1, y1 = round(t.x1 + margin - ox), round(t.y1 + margin - oy)
        busy[y0:y1, x0:x1] = False
        reached["x0"] |= t.x0 - margin <= box.x0
        reached["y0"] |= t.y0 - margin <= box.y0
        reached["x1"] |= t.x1 + margin >= box.x1
        reached["y1"] |= t.y1 + margin >= box.y1
    least = max(2, round(0.01 * width))
    cols = np.nonzero(busy.sum(axis=0) >= least)[0]
    rows = np.nonzero(busy.sum(axis=1) >= least)[0]
    if cols.size == 0 or rows.size == 0:
        return box
    return Box(
        float(ox + cols[0]) if reached["x0"] else box.x0,
        float(oy + rows[0]) if reached["y0"] else box.y0,
        float(ox + cols[-1] + 1) if reached["x1"] else box.x1,
        float(oy + rows[-1] + 1) if reached["y1"] else box.y1,
    )
