"""Box refinement: the `yolov5` detector places edges on a 320x704 input, one input pixel being about
3.4 pixels of a 1080-wide screen, so its boxes are a pixel or more off on every edge. Here each box's
edges are moved onto the evidence of the full-resolution picture, a few pixels at most:

- text: its ink. The simulator (and Android's TextView) boxes a text by its line box: the pen's
  advance horizontally (the ink starts a side bearing inside it) and the line height vertically,
  the baseline and the capitals' height fixed shares of it (Material's text styles, in dp);
- framed elements (images, buttons with a fill or an outline, fields, switches, badges): the
  strongest edge of the frame near each side;
- icons: a square centred on the glyph's ink (a glyph is centred in its box), its size the model's
  or the Material icon size (16, 24, ... dp) within 1.5 dp of it.

A screen has one density (dp per pixel): the one its texts' line boxes and its icons' sizes fit
best. An edge with no clear evidence stays where the model put it; a text no line box fits
(another font, another size) keeps the model's top and bottom and takes only its ink's sides."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ...elements import Element
from ...geometry import Box

MIN_CONTRAST = 28  # grey levels between ink and its background below which nothing is refined


def _window(image: np.ndarray, box: Box, mx: float, my: float) -> tuple[np.ndarray, int, int]:
    height, width = image.shape[:2]
    x0, y0 = max(0, int(np.floor(box.x0 - mx))), max(0, int(np.floor(box.y0 - my)))
    x1, y1 = min(width, int(np.ceil(box.x1 + mx))), min(height, int(np.ceil(box.y1 + my)))
    return image[y0:y1, x0:x1], x0, y0


def _contrast(crop: np.ndarray) -> np.ndarray:
    """Each pixel's largest channel difference from the crop's background (the median of its rim)."""
    rim = np.concatenate(
        [crop[:2].reshape(-1, 3), crop[-2:].reshape(-1, 3), crop[:, :2].reshape(-1, 3), crop[:, -2:].reshape(-1, 3)]
    )
    background = np.median(rim, axis=0).astype(np.int16)
    steps = np.abs(crop.astype(np.int16) - background)
    return np.maximum(np.maximum(steps[..., 0], steps[..., 1]), steps[..., 2])


def ink_mask(crop: np.ndarray) -> np.ndarray | None:
    """The crop's ink at half its contrast (where a blurred edge lies), None when it has too little."""
    contrast = _contrast(crop)
    flat = contrast.ravel()
    peak = float(np.partition(flat, int(0.995 * (flat.size - 1)))[int(0.995 * (flat.size - 1))])
    if peak < MIN_CONTRAST:
        return None
    return contrast > peak / 2


def baseline(rows: np.ndarray) -> int | None:
    """The row under a text line's baseline: where the ink per row drops most (descenders are few)."""
    if rows.max() <= 0:
        return None
    drop = rows[:-1].astype(float) - rows[1:]
    inked = np.nonzero(rows)[0]
    lower = drop.copy()
    lower[: inked[0] + (inked[-1] - inked[0]) // 2] = -np.inf  # the baseline is in the ink's lower half
    return int(np.argmax(lower)) + 1


# Material's text styles as the simulator sets them: line height (dp), where the baseline lies in
# the line and how tall capitals and ascenders stand over it, both as shares of the line height
# (measured on the simulator's fonts, "lm"-anchored lines; one line height serves several sizes).
TEXT_STYLES = (
    (16, 0.762, 0.55),  # captions, navigation labels
    (16, 0.714, 0.48),  # overlines (capitals, 11 sp)
    (20, 0.743, 0.505),  # body small, labels
    (22, 0.745, 0.512),  # body
    (24, 0.714, 0.508),  # subtitles, item titles
    (28, 0.762, 0.575),  # titles
    (28, 0.776, 0.597),  # toolbars, keys (22 sp)
    (32, 0.762, 0.57),  # headlines
    (40, 0.78, 0.608),  # display
)
CAP_WEIGHT = 3.0  # how much a capital height unlike the line's counts, against the model's edges
DENSITIES = (0.9, 1.0, 1.12)
DENSITY_EVIDENCE, DENSITY_MARGIN = 4, 0.97
ICON_SIZES = (16, 18, 20, 24, 32, 36, 40, 48)  # dp: Material's icon sizes
NAV_ICON = 26  # dp: a navigation bar's buttons; evidence of the density, too near 24 dp to snap to
ICON_WEIGHT = 2.0
ICON_SNAP = 1.5  # dp: how far from one of ICON_SIZES a box's size is taken for it
SCREEN_DP = 411.43  # a phone screen's width in dp
SIDE_BEARING = (0.045, 0.035)  # the pen's advance beyond the ink, left and right, as shares of the line height


def _line_boxes(width: int, density: float) -> list[tuple[float, float, float]]:
    """(line height, baseline offset, capital height) in pixels for a screen `width` pixels wide at `density`."""
    dp = width / SCREEN_DP * density
    return [(h * dp, base * h * dp, cap * h * dp) for h, base, cap in TEXT_STYLES]


def _extent(inked: np.ndarray, start: int, stop: int, gap: int) -> tuple[int, int] | None:
    """The first and last inked index of `inked` reached from the ink inside [start, stop) across
    gaps of at most `gap`."""
    inside = np.nonzero(inked[max(0, start) : max(0, stop)])[0]
    if not len(inside):
        return None
    first, last = inside[0] + max(0, start), inside[-1] + max(0, start)
    marks = np.nonzero(inked)[0]
    for k in marks[marks < first][::-1]:
        if first - k > gap:
            break
        first = k
    for k in marks[marks > last]:
        if k - last > gap:
            break
        last = k
    return int(first), int(last)


@dataclass(frozen=True)
class TextInk:
    left: float  # the ink's first column
    right: float  # after its last column
    under: float | None  # the row under the last line's baseline
    cap: float  # the height of the last line's tallest ink over its baseline


def text_ink(image: np.ndarray, box: Box) -> TextInk | None:
    h = box.height
    crop, ox, oy = _window(image, box, min(10.0, 0.2 * h), 3.0)
    ink = ink_mask(crop)
    if ink is None:
        return None
    top, bottom = int(round(box.y0 + 2 - oy)), int(round(box.y1 - 2 - oy))
    band = ink[max(0, top) : max(1, bottom)].any(axis=0)
    columns = _extent(band, int(round(box.x0 + 2 - ox)), int(round(box.x1 - 2 - ox)), max(2, int(0.3 * h)))
    if columns is None:
        return None
    rows = ink[:, columns[0] : columns[1] + 1].sum(axis=1)
    line = baseline(rows)
    if line is None:
        return TextInk(columns[0] + ox, columns[1] + 1 + ox, None, 0.0)
    above = np.nonzero(rows[:line])[0]
    gaps = np.nonzero(np.diff(above) > 1)[0]  # the last line's ink starts after the last empty row
    first = above[gaps[-1] + 1] if len(gaps) else above[0]
    return TextInk(columns[0] + ox, columns[1] + 1 + ox, line + oy, float(line - first))


def _line_fit(box: Box, ink: TextInk, lines_of: list[tuple[float, float, float]]) -> tuple[float, float, float]:
    """(cost, top, bottom): the line box of one to four lines whose last baseline is the ink's,
    nearest the model's box and the ink's capital height (cost: the two edges' distances, and
    the capital height's)."""
    best = (np.inf, box.y0, box.y1)
    if ink.under is None:
        return best
    for height, offset, cap in lines_of:
        for lines in range(1, 5):
            top = ink.under - offset - (lines - 1) * height
            cost = abs(top - box.y0) + abs(top + lines * height - box.y1) + CAP_WEIGHT * min(abs(ink.cap - cap), 4.0)
            if cost < best[0]:
                best = (cost, top, top + lines * height)
    return best


def _tolerance(box: Box) -> float:
    return max(4.0, 0.1 * box.height) + CAP_WEIGHT * 2


def screen_density(width: int, texts: list[tuple[Box, TextInk]], icons: list[Box]) -> float:
    """The screen's density (one for all its text and icons): the usual 1 unless another makes its
    line boxes and icon sizes fit clearly better (by DENSITY_MARGIN)."""
    fitted = [(box, ink) for box, ink in texts if ink.under is not None]
    squares = [(b.width + b.height) / 2 for b in icons if abs(b.width - b.height) < 0.12 * (b.width + b.height) / 2]

    def misfit(density: float) -> float:
        lines_of = _line_boxes(width, density)
        sizes = np.array((*ICON_SIZES, NAV_ICON)) * width / SCREEN_DP * density
        text = sum(min(_line_fit(box, ink, lines_of)[0], 2 * _tolerance(box)) for box, ink in fitted)
        return text + sum(min(float(np.abs(sizes - size).min()), 3.0) * ICON_WEIGHT for size in squares)

    if len(fitted) + len(squares) < DENSITY_EVIDENCE:
        return 1.0
    usual = misfit(1.0)
    other = min((d for d in DENSITIES if d != 1.0), key=misfit)
    return other if misfit(other) < DENSITY_MARGIN * usual else 1.0


def filled(ink: TextInk, box: Box) -> bool:
    """Whether a text's 'ink' is rather the shape it is set on (a badge, a chip): as tall as its box."""
    return ink.cap >= 0.8 * box.height


def text_box(box: Box, ink: TextInk, lines_of: list[tuple[float, float, float]]) -> Box:
    """A text line's (or paragraph's) box from its ink: the ink's sides plus the side bearings, the
    line box that puts the last line's baseline where it is, as close as any to the model's box."""
    h = box.height
    x0, x1 = ink.left - SIDE_BEARING[0] * h, ink.right + SIDE_BEARING[1] * h
    if x1 - x0 < 0.5 * box.width:
        x0, x1 = box.x0, box.x1  # ink in a small part of the box: not this text's
    y0, y1 = box.y0, box.y1
    if ink.under is not None:
        cost, top, bottom = _line_fit(box, ink, lines_of)
        if cost <= _tolerance(box):
            y0, y1 = top, bottom
    return Box(round(x0), round(y0), round(x1), round(y1))


def icon_box(image: np.ndarray, box: Box, dp: float | None) -> Box:
    """An icon's square box centred on its glyph's ink (a glyph is centred in its box), as large as
    the model's box, or as one of Material's icon sizes near it (`dp`: the screen's; None: not known)."""
    w, h = box.width, box.height
    size = (w + h) / 2
    if abs(w - h) > 0.12 * size:
        return box  # not a square glyph box
    if dp is not None:
        sizes = np.array(ICON_SIZES) * dp
        nearest = float(sizes[np.argmin(np.abs(sizes - size))])
        if abs(nearest - size) <= ICON_SNAP * dp:
            size = nearest
    crop, ox, oy = _window(image, box, 2.0, 2.0)
    ink = ink_mask(crop)
    if ink is None:
        return box
    ys, xs = np.nonzero(ink)
    cx, cy = (xs.min() + xs.max() + 1) / 2 + ox, (ys.min() + ys.max() + 1) / 2 + oy
    if abs(cx - box.center.x) > 0.15 * size or abs(cy - box.center.y) > 0.15 * size:
        return box
    return Box(cx - size / 2, cy - size / 2, cx + size / 2, cy + size / 2)


EDGE_CONTRAST = 16  # grey levels a frame's edge steps by, at least
FRAME_REACH = 0.06  # how far a frame's edge is looked for, as a share of the element's size
FRAMED = ("Image", "TextButton", "EditText", "Switch", "CheckedTextView")


def _edge(steps: np.ndarray) -> float | None:
    """Where in `steps` (the step between row k-1 and row k at k) the frame's edge is: its largest
    step, to a fraction of a pixel; None when no step stands out."""
    k = int(np.argmax(steps))
    peak = float(steps[k])
    if peak < EDGE_CONTRAST or peak < 2.5 * float(np.median(steps)):
        return None
    if 0 < k < len(steps) - 1:
        left, right = float(steps[k - 1]), float(steps[k + 1])
        bend = left - 2 * peak + right
        if bend < 0:
            return k + 0.5 * (left - right) / bend
    return float(k)


def _side(image: np.ndarray, at: float, reach: float, across: tuple[float, float], vertical: bool) -> float | None:
    """The frame edge nearest `at` (a row, or a column when `vertical`) within `reach`, found on the
    band `across` of columns (rows)."""
    limit = image.shape[1] if vertical else image.shape[0]
    lo, hi = max(1, int(np.floor(at - reach))), min(limit, int(np.ceil(at + reach)) + 1)
    a0, a1 = int(round(across[0])), int(round(across[1]))
    if hi - lo < 3 or a1 - a0 < 3:
        return None
    strip = image[a0:a1, lo - 1 : hi] if vertical else image[lo - 1 : hi, a0:a1].transpose(1, 0, 2)
    steps = np.abs(np.diff(strip.astype(np.int16), axis=1)).max(axis=2)  # (band, positions)
    found = _edge(np.median(steps, axis=0))
    return None if found is None else lo + found


def frame_box(image: np.ndarray, box: Box) -> Box:
    """A framed element's box on the strongest step of its frame near each side, looked for on the
    middle of the side (corners may be round)."""
    w, h = box.width, box.height
    reach_x, reach_y = (float(np.clip(FRAME_REACH * extent, 3.0, 48.0)) for extent in (w, h))
    rows = (box.center.y - max(1.5, 0.1 * h), box.center.y + max(1.5, 0.1 * h))
    columns = (box.center.x - max(1.5, 0.1 * w), box.center.x + max(1.5, 0.1 * w))
    x0 = _side(image, box.x0, reach_x, rows, True)
    x1 = _side(image, box.x1, reach_x, rows, True)
    y0 = _side(image, box.y0, reach_y, columns, False)
    y1 = _side(image, box.y1, reach_y, columns, False)
    return Box(
        box.x0 if x0 is None else x0,
        box.y0 if y0 is None else y0,
        box.x1 if x1 is None else x1,
        box.y1 if y1 is None else y1,
    )


def refined(image: np.ndarray, elements: list[Element]) -> list[Element]:
    """`elements` with each box moved onto the picture's evidence (`image`: RGB, full resolution;
    any other picture leaves them as they are)."""
    if image.ndim != 3 or image.shape[2] < 3 or not elements:
        return elements
    image = image[..., :3]
    height, width = image.shape[:2]
    boxes = {k: e.box for k, e in enumerate(elements)}
    texts = {k: text_ink(image, e.box) for k, e in enumerate(elements) if e.cls == "Text"}
    shapes = {k for k, ink in texts.items() if ink is not None and filled(ink, elements[k].box)}
    texts = {k: ink for k, ink in texts.items() if k not in shapes}
    found = [(elements[k].box, ink) for k, ink in texts.items() if ink is not None]
    dp = None
    icons = [e.box for e in elements if e.cls == "Icon"]
    if found or icons:
        density = screen_density(width, found, icons)
        dp = width / SCREEN_DP * density
        lines_of = _line_boxes(width, density)
        boxes.update({k: text_box(elements[k].box, ink, lines_of) for k, ink in texts.items() if ink is not None})
    boxes.update({k: icon_box(image, e.box, dp) for k, e in enumerate(elements) if e.cls == "Icon"})
    boxes.update({k: frame_box(image, e.box) for k, e in enumerate(elements) if e.cls in FRAMED or k in shapes})
    out = []
    for k, element in enumerate(elements):
        box = boxes[k].clipped(width, height)
        out.append(replace(element, box=box) if box != element.box and box.width >= 1 and box.height >= 1 else element)
    return out
