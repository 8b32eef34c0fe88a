"""Find a soft keyboard: three or more stacked rows of at least seven similar keys in the bottom half,
keys that nearly touch (a grid of icons has wide gaps), as the detector boxes them. Where it boxes no
such keys (rounded keys with gaps between them, letters without key shapes: most real keyboards) the
picture itself is looked at: `keyboard_rows` finds stacked rows of evenly spaced keys or letters.

The keyboard becomes one `Keyboard` element (the precondition `Text()` checks) and its keys leave
the document: the LLM types with `Text()`, it never taps letters."""

from __future__ import annotations

from statistics import median

import numpy as np

from ..elements import Element
from ..geometry import Box
from .keyboard_rows import find_keyboard_rows, in_rows, strip_top

MIN_KEYS_PER_ROW = 7
MIN_ROWS = 3
KEY_WIDTH = (0.025, 0.15)  # of the screen width: a letter glyph up to a wide key
ROW_SPREAD = 0.6  # a key row spans at least this share of the width
ROW_COVER = 0.7  # and its keys cover this share of their span: keys nearly touch


def _outermost(boxes: list[Box]) -> list[Box]:
    """Drop a box lying inside another (a key's letter inside the key)."""
    return [b for b in boxes if not any(o is not b and o.area > b.area and o.ioa(b) > 0.8 for o in boxes)]


def _key_row(row: list[Box], width: float) -> bool:
    keys = sorted(_outermost(row), key=lambda b: b.x0)
    if len(keys) < MIN_KEYS_PER_ROW:
        return False
    heights = [k.height for k in keys]
    if max(heights) > 1.8 * median(heights):
        return False
    span = keys[-1].x1 - keys[0].x0
    covered = sum(k.width for k in keys)
    return span >= ROW_SPREAD * width and covered >= ROW_COVER * span


def find_keyboard(elements: list[Element], size: tuple[int, int], image: np.ndarray | None = None) -> Box | None:
    """The keyboard's box (full width), from the detector's keys, else from the picture's key rows."""
    found = touching_keys(elements, size)
    if image is None:
        return found
    if found is None:
        return find_keyboard_rows(image)
    keys_top, pitch = found.y0, found.width / 10  # a keyboard's ten keys across
    top = strip_top(image, keys_top, pitch)
    return found if top is None else Box(found.x0, top, found.x1, found.y1)


def touching_keys(elements: list[Element], size: tuple[int, int]) -> Box | None:
    width, height = size
    low, high = KEY_WIDTH[0] * width, KEY_WIDTH[1] * width
    candidates = [
        e.box
        for e in elements
        if e.box.center.y > height / 2 and low <= e.box.width <= high and e.box.height <= high * 1.5
    ]
    rows = [r for r in in_rows(candidates) if _key_row(r, width)]
    best: list[list[Box]] = []
    run: list[list[Box]] = []
    for row in rows:  # the longest run of key rows that follow one another closely
        if run:
            pitch = median(b.height for b in row) * 2.2
            if Box.union_all(row).y0 - Box.union_all(run[-1]).y1 > pitch:
                run = []
        run.append(row)
        if len(run) > len(best):
            best = list(run)
    if len(best) < MIN_ROWS:
        return None
    top = min(b.y0 for b in best[0])
    last = Box.union_all(best[-1])
    pitch = (last.y0 - Box.union_all(best[0]).y0) / (len(best) - 1)
    reach = last.y1 + 1.2 * pitch  # the row of space and enter under the letters
    bottom = max([last.y1] + [e.box.y1 for e in elements if top <= e.box.center.y <= reach])
    margin = 0.25 * (pitch - median(b.height for b in best[0]))
    return Box(0, max(0.0, top - margin), width, min(float(height), bottom + margin))


def keyboard_element(box: Box) -> Element:
    return Element(0, "Keyboard", box, source="keyboard")


def outside_keyboard(elements: list[Element], keyboard: Box | None) -> list[Element]:
    if keyboard is None:
        return elements
    return [e for e in elements if not keyboard.contains(e.box.center)]
