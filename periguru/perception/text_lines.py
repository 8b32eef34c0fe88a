"""Join OCR word boxes that lie on one line into one text line, as a reader sees it."""

from __future__ import annotations

from ..elements import Element
from ..geometry import Box

SAME_LINE_OVERLAP = 0.6  # vertical overlap, as a share of the shorter box's height
SIMILAR_HEIGHT = 2.0  # the taller box may be this many times the shorter (x-height words: "on")
WORD_GAP = 0.6  # the widest gap inside a line, in line heights


def _same_line(a: Box, b: Box, max_gap: float) -> bool:
    low, high = min(a.height, b.height), max(a.height, b.height)
    if low <= 0 or high > SIMILAR_HEIGHT * low:
        return False
    overlap = min(a.y1, b.y1) - max(a.y0, b.y0)
    if overlap < SAME_LINE_OVERLAP * low:
        return False
    gap = max(a.x0, b.x0) - min(a.x1, b.x1)
    return gap <= max_gap * high


def merge_lines(texts: list[Element], max_gap: float = WORD_GAP) -> list[Element]:
    """Merge left to right: each box joins the line it continues, if any, else starts a new one."""
    lines: list[Element] = []
    for word in sorted(texts, key=lambda t: (t.box.x0, t.box.y0)):
        line = next((ln for ln in lines if ln.box.x0 <= word.box.x0 and _same_line(ln.box, word.box, max_gap)), None)
        if line is None:
            lines.append(Element(0, "Text", word.box, word.text, score=word.score, source=word.source))
            continue
        line.text = f"{line.text} {word.text}".strip()
        line.score = min(line.score, word.score)
        line.box = line.box.union(word.box)
    return sorted(lines, key=lambda ln: (ln.box.y0, ln.box.x0))
