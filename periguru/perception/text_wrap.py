"""Did a line wrap, or does the next line start a text of its own?

A layout breaks a line only where its next word would not fit. So when the first word of the line
below would have fitted after the line above (before the next thing on its row, or the screen's
edge), the two are separate texts (a title and its subtitle, rows of a table, lines of code),
however alike they look."""

from __future__ import annotations

import numpy as np

from ..elements import Element
from ..geometry import Box

OBSTACLE_STEP = 16  # grey levels an edge steps by, between columns two pixels apart
EDGE_SHARE = 0.25  # of the rows of a line's ink the edge crosses
PADDING_EM = 2.0  # a wrapped line may end this far (in font sizes) before the row's end
SPACE_EM = 0.3


def room_beside(image: np.ndarray, ink: Box) -> tuple[float, float]:
    """(left, right): how far the row of a line's ink is free of anything else on either side. An
    obstacle is an edge (a step between neighbouring columns across a good part of the row), so
    that a gradient behind the text is no obstacle."""
    height, width = image.shape[:2]
    x0, y0, x1, y1 = (int(round(v)) for v in ink.clipped(width, height).to_list())
    if y1 - y0 < 2 or x1 - x0 < 2:
        return 0.0, float(width)
    band = image[y0:y1].astype(np.int16)
    steps = np.zeros(width, dtype=bool)
    edge_rows = (np.abs(band[:, 2:] - band[:, :-2]).max(axis=2) >= OBSTACLE_STEP).sum(axis=0)
    steps[1:-1] = edge_rows >= max(2, EDGE_SHARE * (y1 - y0))
    clear = max(2, int(0.15 * (y1 - y0)))  # anti-aliasing right beside the glyphs
    right = np.flatnonzero(steps[x1 + clear :])
    left = np.flatnonzero(steps[: max(0, x0 - clear)])
    return (float(left[-1] + 1) if left.size else 0.0, float(x1 + clear + right[0]) if right.size else float(width))


def _first_word_width(line: Element) -> float:
    text = line.text.strip()
    if not text:
        return 0.0
    return line.box.width * len(text.split()[0]) / len(text)


def would_have_fitted(above: Element, below: Element, room: tuple[float, float], em: float) -> bool:
    """Whether the first word of `below` had room after `above` (left-aligned), or around it
    (centred text grows both ways)."""
    left, right = room
    needed = SPACE_EM * em + _first_word_width(below)
    pad = PADDING_EM * em
    if abs(below.box.x0 - above.box.x0) <= 0.6 * em:
        return above.box.x1 + needed <= right - pad
    centre = above.box.center.x
    half = min(centre - left, right - centre) - pad
    return above.box.width + needed <= 2 * half
