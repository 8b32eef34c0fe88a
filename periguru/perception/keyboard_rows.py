"""Find a soft keyboard in the picture itself, for keyboards whose keys the detector does not box as
touching keys: rounded keys with gaps between them, or letters with no key shapes at all (Gboard-like,
AnySoftKeyboard, Simple Keyboard, iOS).

The marks of the bottom part of the screen (each closed outline or glyph of its edge map) are sorted
into rows; a key row is a run of at least `MIN_RUN` marks whose centres follow one another at one
pitch, a tenth of the width or so (a keyboard's 9 to 12 keys across). A keyboard is a stack of such
rows at the same pitch, at least two of them of `FULL_RUN` keys, whose first row starts below `MIN_TOP`
of the height (a grid of icons that goes on up the screen is no keyboard; one of nine or more columns
wholly in the bottom half would be taken for one). Its panel reaches down to the row of the space bar
and up over the strip of suggestions or tools drawn on the panel's own colour. Wide pictures are looked
at scaled down to `WORK_WIDTH`."""

from __future__ import annotations

from statistics import median

import cv2
import numpy as np

from ..geometry import Box

PITCH = (1 / 14, 1 / 7.5)  # of the width: 7.5 to 14 keys across
PITCH_TOLERANCE = 0.12  # neighbouring centres this close to the row's pitch
MIN_RUN = 7  # marks in a key row ("zxcvbnm")
FULL_RUN = 9  # marks in a full key row; a keyboard has two or more of them
MIN_ROWS = 3
ROW_GAP = 1.5  # pitches: at most this far below the row above (rows are taller than keys are wide)
MAX_ROWS = 9  # key rows and the rows of small hint glyphs over the letters
MIN_TOP = 0.45  # of the height: a keyboard's first row starts below this
SEARCH_FROM = 0.25  # of the height: marks above are not looked at (a grid reaching up here is no keyboard)
STRIP = 2.0  # pitches: how far above the keys the panel's strip may reach
MIN_STRIP = 0.5  # pitches: a strip is at least this tall (less is the panel's margin)
MARGIN = 0.05  # pitches of panel kept around the keys
PANEL_SHARE = 0.5  # of a pixel row in the panel's colour: still the panel
PANEL_COLOUR = 12  # grey levels
WORK_WIDTH = 540  # px: wider pictures are looked at scaled down to this width
EDGE = (25, 50)  # Canny's thresholds: a light key on a light panel differs by some 20 grey levels


def marks(gray: np.ndarray, y_from: int) -> list[Box]:
    """The bounding boxes of the connected pieces of the edge map below `y_from`."""
    edges = cv2.Canny(cv2.GaussianBlur(gray[y_from:], (3, 3), 0), EDGE[0], EDGE[1])
    _, _, stats, _ = cv2.connectedComponentsWithStats(edges, connectivity=8)
    return [Box(float(x), float(y + y_from), float(x + w), float(y + y_from + h)) for x, y, w, h, _ in stats[1:]]


def _outermost(boxes: list[Box]) -> list[Box]:
    """Drop a box lying inside another (a key's letter inside the key's outline)."""
    kept: list[Box] = []
    for box in sorted(boxes, key=lambda b: -b.area):
        if not any(o.x0 <= box.x0 and o.y0 <= box.y0 and o.x1 >= box.x1 and o.y1 >= box.y1 for o in kept):
            kept.append(box)
    return kept


def in_rows(boxes: list[Box]) -> list[list[Box]]:
    """The boxes in rows, top to bottom: a box joins the row above it when its centre lies within
    0.35 of its height of that row's median centre (shared by the key and the glyph finders)."""
    rows: list[list[Box]] = []
    for box in sorted(boxes, key=lambda b: b.center.y):
        if rows and abs(box.center.y - median(b.center.y for b in rows[-1])) < 0.35 * box.height:
            rows[-1].append(box)
        else:
            rows.append([box])
    return rows


def _pieces_joined(row: list[Box]) -> list[Box]:
    """One box per glyph: pieces of a row that share columns (a letter's outline and its counter,
    a stem drawn apart from its bowl) are one mark; neighbouring keys and letters never overlap."""
    joined: list[Box] = []
    for box in sorted(row, key=lambda b: b.x0):
        last = joined[-1] if joined else None
        if last is not None and box.x0 < last.x1:
            joined[-1] = Box.union_all([last, box])
        else:
            joined.append(box)
    return joined


def key_run(row: list[Box], width: float) -> tuple[list[Box], float]:
    """The longest run of neighbouring marks whose centres follow one another at one key pitch, and
    that pitch (0 without a run of two)."""
    marks_ = sorted(_pieces_joined(row), key=lambda b: b.center.x)
    low, high = PITCH[0] * width, PITCH[1] * width
    best: tuple[list[Box], float] = ([], 0.0)
    start = 0
    while start < len(marks_) - 1:
        gaps: list[float] = []
        end = start
        while end + 1 < len(marks_):
            gap = marks_[end + 1].center.x - marks_[end].center.x
            pitch = median(gaps) if gaps else gap
            if not low <= gap <= high or abs(gap - pitch) > PITCH_TOLERANCE * pitch:
                break
            if max(marks_[end].width, marks_[end + 1].width) > 1.05 * pitch:
                break
            gaps.append(gap)
            end += 1
        if end - start + 1 > len(best[0]):
            best = (marks_[start : end + 1], median(gaps) if gaps else 0.0)
        start = max(end, start + 1)
    return best


def _key_stack(rows: list[tuple[list[Box], float]]) -> list[tuple[list[Box], float]]:
    """The longest stack of key rows at one pitch that follow one another closely."""
    best: list[tuple[list[Box], float]] = []
    stack: list[tuple[list[Box], float]] = []
    for keys, pitch in rows:
        if stack:
            above, above_pitch = stack[-1]
            gap = Box.union_all(keys).y0 - Box.union_all(above).y1
            if abs(pitch - above_pitch) > PITCH_TOLERANCE * above_pitch or gap > ROW_GAP * above_pitch:
                stack = []
        stack.append((keys, pitch))
        if len(stack) > len(best):
            best = list(stack)
    return best


def strip_top(image: np.ndarray, keys_top: float, pitch: float) -> float | None:
    """The top of a strip of suggestions or tools over the keys, drawn on the panel's colour: up from
    the keys over the pixel rows mostly in that colour, to where the app begins. None where the panel
    reaches less than `MIN_STRIP` pitches above the keys, or no such edge is near."""
    top = int(keys_top)
    if top < 3:
        return None
    channels = image.shape[-1] if image.ndim == 3 else 1
    colour = np.median(image[top - 2].reshape(-1, channels), axis=0)
    limit = max(0, int(keys_top - STRIP * pitch))
    for y in range(top - 1, limit - 1, -1):
        row = image[y].reshape(-1, channels).astype(np.int16)
        if np.all(np.abs(row - colour) <= PANEL_COLOUR, axis=1).mean() < PANEL_SHARE:
            return float(y + 1) if keys_top - (y + 1) >= MIN_STRIP * pitch else None
    return None


def find_keyboard_rows(image: np.ndarray) -> Box | None:
    """The keyboard's panel, full width, where the bottom of the picture shows stacked key rows."""
    gray = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY) if image.ndim == 3 else image
    scale = min(1.0, WORK_WIDTH / gray.shape[1])
    if scale < 1.0:
        gray = cv2.resize(gray, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    found = _key_rows_panel(gray)
    if found is None:
        return None
    top, bottom, pitch = (v / scale for v in found)
    height, width = image.shape[:2]
    top = strip_top(image, top, pitch) or top - MARGIN * pitch
    return Box(0, max(0.0, top), width, min(float(height), bottom + MARGIN * pitch))


def _key_rows_panel(gray: np.ndarray) -> tuple[float, float, float] | None:
    """The top of the key rows, the bottom of the space bar's row and the key pitch, or None."""
    height, width = gray.shape[:2]
    found = marks(gray, int(SEARCH_FROM * height))
    small = [b for b in found if b.width <= PITCH[1] * width and 4 <= b.height <= 2 * PITCH[1] * width]
    runs = [key_run(row, width) for row in in_rows(_outermost(small))]
    key_rows = sorted((r for r in runs if len(r[0]) >= MIN_RUN), key=lambda r: Box.union_all(r[0]).y0)
    stack = _key_stack(key_rows)
    if not MIN_ROWS <= len(stack) <= MAX_ROWS or sum(len(keys) >= FULL_RUN for keys, _ in stack) < 2:
        return None
    first = Box.union_all(stack[0][0])
    last = Box.union_all(stack[-1][0])
    if first.y0 < MIN_TOP * height:
        return None
    pitch = median(p for _, p in stack)
    reach = last.y1 + 1.5 * pitch  # the row of the space bar under the letters
    bottom = max([last.y1] + [b.y1 for b in found if b.width < 0.95 * width and last.y1 <= b.center.y <= reach])
    return first.y0, bottom, pitch
