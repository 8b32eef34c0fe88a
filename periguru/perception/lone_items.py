"""Lists of one. A list that shows a single item has no repetition to find, so its item is known
by its shape (Material list patterns):
- a row: a title over a subtitle, both starting at one edge, beside an icon or a picture at the
  screen's edge (an order, a cart line), with nothing else on its band;
- a card: a wide block holding a picture and at least two lines of text under it (a lead story).
"""

from __future__ import annotations

from ..elements import Element
from ..geometry import Box
from .chrome import dp
from .hints import BLOCK

VISUALS = ("Icon", "Image")
CARD_CLASSES = ("Image", BLOCK)
EDGE = 0.15  # of the width: a row's icon or picture sits this close to the screen's side
CARD_WIDTH = 0.7  # of the width: a card is at least this wide
ROW_MAX_DP = 120  # a list row is at most this tall
ROW_PAD_DP = 12  # list rows have this much space above and below their contents
TITLE_SIZE = 1.3  # a row's title is at most this much taller than its subtitle (16 over 14 sp);
# a profile's header has a larger name


def _overlap(a: Box, b: Box) -> float:
    return max(0.0, min(a.y1, b.y1) - max(a.y0, b.y0))


def _subtitle(title: Element, texts: list[Element], reach: float) -> Element | None:
    t = title.box
    return next(
        (
            s
            for s in texts
            if s is not title
            and abs(s.box.x0 - t.x0) <= reach
            and -0.3 * t.height <= s.box.y0 - t.y1 <= 0.6 * t.height
            and s.box.height <= t.height <= TITLE_SIZE * s.box.height
        ),
        None,
    )


def _row(
    title: Element, texts: list[Element], visuals: list[Element], others: list[Element], size: tuple[int, int]
) -> Box | None:
    width = float(size[0])
    unit = dp(size)
    subtitle = _subtitle(title, texts, 4 * unit)
    if subtitle is None:
        return None
    band = title.box.union(subtitle.box)
    right = max(title.box.x1, subtitle.box.x1)

    def beside(v: Element) -> bool:
        return _overlap(v.box, band) >= 0.5 * min(v.box.height, band.height)

    leading = [v for v in visuals if beside(v) and v.box.x1 <= band.x0 and v.box.x0 <= EDGE * width]
    trailing = [v for v in visuals if beside(v) and v.box.x0 >= right and v.box.x1 >= (1 - EDGE) * width]
    if not leading and not trailing:
        return None
    row = Box.union_all([band] + [v.box for v in leading + trailing])
    if row.height > ROW_MAX_DP * unit:
        return None
    for e in others:  # a line of a paragraph or a form above or below is no list row
        if e is title or e is subtitle or any(e is v for v in leading + trailing):
            continue
        if _overlap(e.box, row) > 0 and e.box.x1 > band.x0 and e.box.x0 < right:
            return None
        if (
            e.cls == "Text"
            and abs(e.box.x0 - band.x0) <= 4 * unit
            and min(abs(e.box.y1 - band.y0), abs(e.box.y0 - band.y1)) <= 0.5 * title.box.height
        ):
            return None
    return row


def _card(block: Element, texts: list[Element], size: tuple[int, int]) -> bool:
    box = block.box
    inside = [t for t in texts if box.ioa(t.box) >= 0.8]
    return (
        block.cls in CARD_CLASSES
        and box.width >= CARD_WIDTH * size[0]
        and len(inside) >= 2
        and min(t.box.y0 for t in inside) >= box.y0 + 0.3 * box.height
    )


def lone_items(elements: list[Element], size: tuple[int, int]) -> list[Element]:
    """List elements, each holding one ListItem (a card stays an element of its own inside it)."""
    width, unit = float(size[0]), dp(size)
    texts = [e for e in elements if e.cls == "Text"]
    visuals = [e for e in elements if e.cls in VISUALS]
    found = [block.box for block in elements if _card(block, texts, size)]
    for title in sorted(texts, key=lambda e: e.box.y0):
        if any(box.ioa(title.box) >= 0.8 for box in found):
            continue
        row = _row(title, texts, visuals, elements, size)
        if row is not None:
            pad = ROW_PAD_DP * unit
            found.append(Box(0.0, row.y0 - pad, width, row.y1 + pad))
    lists = []
    for box in found:
        item = Element(0, "ListItem", box, source="dbscan")
        lists.append(Element(0, "List", box, source="dbscan", children=[item]))
    return lists
