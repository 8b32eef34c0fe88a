"""Lines of one paragraph: the lines a layout wrapped from one text are joined again.

Two lines, one under the other, belong to one text when they look alike (same size and colour,
aligned, set at a paragraph's leading) and, where the free room on each line's row is known, the
line above was too full for the first word of the line below (see `text_wrap`), neither is a
bare value ("3/3", "12:50"), and they are not cells of a table: lines whose row neighbours are
alike but separate cells are cells as well."""

from __future__ import annotations

from ..elements import Element
from .text_wrap import would_have_fitted

LINE_EM = 1.42  # line height over font size (as in text_boxes)
SAME_SIZE = 0.08  # line heights of one paragraph differ by at most this share
SAME_COLOUR = 48  # nor their ink colours by more grey levels in any channel
LEADING = 0.3  # consecutive line boxes of a paragraph touch, give or take this many line heights
ALIGNED_EM = 0.6


def _has_letters(text: str) -> bool:
    return any(ch.isalpha() for ch in text)


class Paragraphs:
    def __init__(self, lines: list[Element], colours: list, rooms: list | None = None):
        self.lines, self.colours, self.rooms = lines, colours, rooms
        self.neighbours = self._row_neighbours() if rooms is not None else None

    def _row_neighbours(self) -> list[list[int]]:
        """Each line's neighbours on its row (other lines of two characters or more, not taller:
        an icon read as a letter does not count)."""
        out = []
        for a in self.lines:
            out.append(
                [
                    j
                    for j, b in enumerate(self.lines)
                    if b is not a
                    and len(b.text.replace(" ", "")) >= 2
                    and b.box.height <= 1.5 * a.box.height
                    and min(a.box.y1, b.box.y1) - max(a.box.y0, b.box.y0) >= 0.5 * min(a.box.height, b.box.height)
                    and (b.box.x0 >= a.box.x1 or b.box.x1 <= a.box.x0)
                ]
            )
        return out

    def _alike(self, i: int, j: int, anchor=None) -> bool:
        """Line j could follow line i in one paragraph by its looks; `anchor`: the paragraph's box
        so far, which j aligns with (left or centred)."""
        a, b = self.lines[i].box, self.lines[j].box
        if abs(a.height - b.height) > SAME_SIZE * max(a.height, b.height):
            return False
        if abs(b.y0 - a.y1) > LEADING * a.height:
            return False
        ca, cb = self.colours[i], self.colours[j]
        if ca is None or cb is None or max(abs(x - y) for x, y in zip(ca, cb)) > SAME_COLOUR:
            return False
        em = a.height / LINE_EM
        p = anchor or a
        return abs(b.x0 - p.x0) <= ALIGNED_EM * em or abs(b.center.x - p.center.x) <= ALIGNED_EM * em

    def _wraps(self, i: int, j: int) -> bool:
        above, below = self.lines[i], self.lines[j]
        if not (_has_letters(above.text) and _has_letters(below.text)):
            return False
        assert self.rooms is not None
        return not would_have_fitted(above, below, self.rooms[i], above.box.height / LINE_EM)

    def _cells(self, i: int, j: int) -> bool:
        assert self.neighbours is not None
        return any(
            m != n and self._alike(m, n) and not self._wraps(m, n)
            for m in self.neighbours[i]
            for n in self.neighbours[j]
        )

    def _continues(self, paragraph: Element, i_last: int, i_line: int) -> bool:
        if not self._alike(i_last, i_line, paragraph.box):
            return False
        if self.rooms is None:
            return True
        return self._wraps(i_last, i_line) and not self._cells(i_last, i_line)

    def merged(self) -> list[Element]:
        lines = self.lines
        order = sorted(range(len(lines)), key=lambda i: (lines[i].box.y0, lines[i].box.x0))
        paragraphs: list[tuple[Element, int]] = []  # (paragraph, index of its last line)
        for i in order:
            line = lines[i]
            home = next((k for k, (p, last) in enumerate(paragraphs) if self._continues(p, last, i)), None)
            if home is None:
                paragraphs.append((Element(0, "Text", line.box, line.text, score=line.score, source=line.source), i))
                continue
            p, _ = paragraphs[home]
            p.box, p.text, p.score = p.box.union(line.box), f"{p.text} {line.text}", min(p.score, line.score)
            paragraphs[home] = (p, i)
        return [p for p, _ in paragraphs]
