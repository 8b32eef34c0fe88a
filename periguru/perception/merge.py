"""Combine detected widgets and OCR text lines into one flat list of elements.

- an OCR "text" that is a misread icon glyph (a star read as '★', a menu as '三', a magnifier as
  'Q') gives way to the icon, or becomes one; a number on a small round widget is a badge;
- widget blobs that are really glyphs of a text line give way to the OCR line;
- a check box takes the text line to its right as its label;
- of two boxes that overlap almost entirely (IoU > 0.9), only the better one stays;
- later (`absorb_labels`, after list grouping) a text inside a button or a field becomes its text.
"""

from __future__ import annotations

from ..elements import Element
from ..geometry import Box
from .hints import BLOCK, HINTS
from .icon_boxes import icon_box
from .sorters import rows_order

TEXT_INSIDE_WIDGET = 0.8
GLYPH_INSIDE_TEXT = 0.7
DUPLICATE_IOU = 0.9
SYMBOL_WIDTH = 0.14  # of the screen's shorter side
BADGE_SIDE = 0.06  # a count badge is at most this big (of the shorter side), ~24 dp
LINE_HEIGHT = 0.1  # of the shorter side: a line of text is never this tall (~40 dp)
TEXT_BEARING = ("TextButton", "EditText", "CheckedTextView")
SPREAD = 2.5  # line heights: a button's label and its icon sit closer than this
TILE_LINES = 3  # a tile is this many of its label's line heights tall (a button ~2.4)


def _reading_join(texts: list[Element]) -> str:
    """Lines top to bottom, each left to right (a field's small floating label before its value)."""
    return " ".join(texts[i].text for i in rows_order([t.box for t in texts]))


def _is_glyph_of(widget: Element, text: Element) -> bool:
    """A letter or a word of the text line, possibly boxed as a (square) icon by the detector."""
    w, t = widget.box, text.box
    across = max(0.0, min(w.x1, t.x1) - max(w.x0, t.x0))
    return (
        widget.cls not in TEXT_BEARING + HINTS
        and across >= GLYPH_INSIDE_TEXT * w.width
        and t.y0 <= w.center.y <= t.y1
        and w.height <= 2.6 * t.height
    )


def _covers(widget: Element, text: Element) -> bool:
    """The text's centre lies in the middle of the widget: what OCR read is the widget's glyph."""
    if widget.cls not in ("Icon", "Image", "Text", "CheckedTextView"):
        return False
    w, c = widget.box, text.box.center
    return abs(c.x - w.center.x) <= 0.3 * w.width and abs(c.y - w.center.y) <= 0.3 * w.height


def _strip_icon_prefix(text: Element, widgets: list[Element]) -> None:
    """A label's icon read as its first letter ("Q Search stories"): drop that letter."""
    head, _, rest = text.text.partition(" ")
    if not rest or len(head) != 1 or head.isdigit():
        return
    t = text.box
    for w in widgets:
        b = w.box
        if (
            w.cls == "Icon"
            and b.height >= 0.8 * t.height
            and b.y0 < t.center.y < b.y1
            and b.x0 <= t.x0 + 0.2 * t.height < b.x1 < t.x0 + 2 * t.height
        ):
            text.text, text.box = rest, Box(min(b.x1, t.x1 - 1), t.y0, t.x1, t.y1)
            return


def _icon_misreads(texts: list[Element], widgets: list[Element], size) -> list[Element]:
    """Return the real texts; a glyph read as a symbol turns its widget, or itself, into an Icon,
    and a number on a small round widget (a badge) makes that widget a Text."""
    badge = BADGE_SIDE * min(size)
    kept = []
    for text in texts:
        if len(text.text.strip()) <= 2 and text.box.height > LINE_HEIGHT * min(size):
            continue  # a picture read as a character or two ("0" for a phone case)
        _strip_icon_prefix(text, widgets)
        letters = sum(ch.isalnum() and ch < "\u2e80" for ch in text.text)  # CJK here is a misread glyph
        widget = next((w for w in widgets if _covers(w, text)), None)
        if text.text.isdigit() and len(text.text) <= 3:
            if widget is not None and max(widget.box.width, widget.box.height) <= badge:
                widget.cls, widget.text = "Text", text.text
                continue
            kept.append(text)
        elif letters > 1:
            kept.append(text)
        elif widget is not None:
            widget.cls = "Icon"
        elif letters == 0:
            widgets.append(Element(0, "Icon", text.box, score=text.score, source=text.source))
        else:
            kept.append(text)
    return kept


def _label_of_check_box(box, texts: list[Element], used: set[int]) -> int | None:
    """The text line just right of a check box, centred on it: its label."""
    side = max(box.width, box.height)
    for i, text in enumerate(texts):
        t = text.box
        if (
            i not in used
            and 0 <= t.x0 - box.x1 <= 0.9 * side
            and abs(t.center.y - box.center.y) <= 0.3 * side
            and t.height <= 2.5 * side
        ):
            return i
    return None


def _better(a: Element, b: Element) -> Element:
    """Of two duplicates keep the one that says more, then the more confident one."""
    return max((a, b), key=lambda e: (e.cls not in HINTS, bool(e.text), e.cls in TEXT_BEARING, e.score, e.box.area))


def drop_duplicates(elements: list[Element], iou: float = DUPLICATE_IOU) -> list[Element]:
    kept: list[Element] = []
    for element in sorted(elements, key=lambda e: -e.box.area):
        twin = next((k for k in kept if k.box.iou(element.box) > iou), None)
        if twin is None:
            kept.append(element)
        elif _better(element, twin) is element:
            kept[kept.index(twin)] = element
    return kept


def merge_text_and_widgets(widgets: list[Element], texts: list[Element], size: tuple[int, int]) -> list[Element]:
    widgets = list(widgets)
    texts = _icon_misreads(texts, widgets, size)
    used: set[int] = set()
    merged: list[Element] = []
    for widget in widgets:
        if any(_is_glyph_of(widget, t) for t in texts):
            continue
        if widget.cls == "Text" and not widget.text:  # "glyphs" no OCR read: a symbol (⋯, ★★★) if short
            if widget.box.width > SYMBOL_WIDTH * min(size):
                continue
            widget.cls, widget.box = "Icon", icon_box(widget.box).clipped(*size)
        if widget.cls == "CheckedTextView" and not widget.text:
            label = _label_of_check_box(widget.box, texts, used)
            if label is None:
                widget.cls, widget.box = "Icon", icon_box(widget.box).clipped(*size)
            else:
                widget.box, widget.text = widget.box.union(texts[label].box), texts[label].text
                used.add(label)
        merged.append(widget)
    merged.extend(t for i, t in enumerate(texts) if i not in used)
    return cards_of_many(drop_duplicates(merged))


def _far_apart(a: Box, b: Box, line: float) -> bool:
    """Side by side on one row with more than SPREAD line heights between them."""
    across = min(a.y1, b.y1) - max(a.y0, b.y0) > 0
    return across and max(b.x0 - a.x1, a.x0 - b.x1) > SPREAD * line


def _holds_many(button: Element, elements: list[Element]) -> bool:
    """A button holds one label: what holds two texts set far apart along a row (a title and its
    value, the entries of a legend) is a card."""
    texts = [e for e in elements if e.cls == "Text" and button.box.ioa(e.box) >= TEXT_INSIDE_WIDGET]
    if len(texts) < 2:
        return False
    line = max(t.box.height for t in texts)
    return any(_far_apart(a.box, b.box, line) for a in texts for b in texts if a is not b)


def _tile(box: Element, elements: list[Element]) -> bool:
    """A tall box holding an icon and its label: a tile of a grid, if it has a twin beside it."""
    inside = [e for e in elements if e.cls in ("Text", "Icon") and box.box.ioa(e.box) >= TEXT_INSIDE_WIDGET]
    texts = [e.box.height for e in inside if e.cls == "Text"]
    return bool(texts) and any(e.cls == "Icon" for e in inside) and box.box.height >= TILE_LINES * max(texts)


def _twins(a: Box, b: Box) -> bool:
    """Two boxes of one size side by side on one row."""
    same = abs(a.y0 - b.y0) <= 0.1 * a.height and abs(a.height - b.height) <= 0.1 * a.height
    return same and abs(a.width - b.width) <= 0.1 * a.width and (b.x0 >= a.x1 or a.x0 >= b.x1)


def cards_of_many(elements: list[Element]) -> list[Element]:
    """Buttons that are cards (see `_holds_many`) and fields or buttons that are tiles of a grid
    (each an icon over or beside its label, two or more to a row) become blocks: what they hold
    stands alone."""
    boxes = [e for e in elements if e.cls in ("TextButton", "EditText") and not e.text]
    tiles = [e for e in boxes if _tile(e, elements)]
    for element in boxes:
        if element.cls == "TextButton" and _holds_many(element, elements):
            element.cls = BLOCK
    for tile in tiles:
        if any(other is not tile and _twins(tile.box, other.box) for other in tiles):
            tile.cls = BLOCK
    return elements


def absorb_labels(elements: list[Element]) -> list[Element]:
    """A text inside a button, a field or a check box becomes its text, and an icon inside it
    part of it (after list grouping, which may have turned a block holding a label into a list
    item instead)."""
    parts = [e for e in elements if e.cls in ("Text", "Icon")]
    used: set[int] = set()
    for widget in elements:
        if widget.cls not in TEXT_BEARING:
            continue
        inside = [
            p for p in parts if id(p) not in used and p is not widget and widget.box.ioa(p.box) >= TEXT_INSIDE_WIDGET
        ]
        texts = [p for p in inside if p.cls == "Text"]
        if texts and not widget.text:
            widget.text = _reading_join(texts)
        line = max((t.box.height for t in texts), default=0.0)
        # an icon far from the label (a field's dropdown arrow, a clear button) is its own element
        apart = [p for p in inside if p.cls == "Icon" and texts and all(_far_apart(p.box, t.box, line) for t in texts)]
        used.update(id(p) for p in inside if not any(p is a for a in apart))
    return [e for e in elements if id(e) not in used]
