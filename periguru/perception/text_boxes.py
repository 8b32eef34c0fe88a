"""From the ink of a text line to the box a layout gives it (what UI hierarchies report).

The ink depends on the letters: 'ace' is x-height tall, 'Ag' reaches from cap height to the
descender. Knowing the letters, the font size follows from the ink's height, and from it the
line box, centred on the font's middle line. Proportions are those of common UI fonts (Roboto,
DejaVu, Noto: cap height ~0.72 em, x-height ~0.53 em, descender ~0.21 em)."""

from __future__ import annotations

import numpy as np

from ..elements import Element
from ..geometry import Box
from .ocr_boxes import ink_colour, tighten_to_ink, without_glyph_ends
from .text_lines import merge_lines
from .text_paragraphs import Paragraphs
from .text_wrap import room_beside

CAP_EM, X_EM, DESCENT_EM = 0.72, 0.53, 0.21
MIDDLE_EM = 0.34  # the font's middle line (between ascender and descender) over the baseline
LINE_EM = 1.42  # line height over font size in UI type scales (1.27 to 1.5)
TALL = set("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789bdfhijklt!?#$%&@()[]{}/\\|'\"")
LOW = set("gjpqyQ(),;[]{}|$@_")


def font_size(ink: Box, text: str) -> float:
    """The em size (font size in pixels) that explains the ink's height for these letters."""
    top = CAP_EM if any(ch in TALL for ch in text) else X_EM
    bottom = DESCENT_EM if any(ch in LOW for ch in text) else 0.0
    return ink.height / (top + bottom)


def line_box(ink: Box, text: str, line_em: float = LINE_EM) -> Box:
    em = font_size(ink, text)
    baseline = ink.y1 - (DESCENT_EM * em if any(ch in LOW for ch in text) else 0.0)
    middle = baseline - MIDDLE_EM * em
    half = line_em * em / 2
    return Box(ink.x0, middle - half, ink.x1, middle + half)


def as_line_boxes(lines: list[Element], line_em: float = LINE_EM) -> list[Element]:
    for line in lines:
        if line.box.height > 0:
            line.box = line_box(line.box, line.text, line_em)
    return lines


def merge_paragraphs(lines: list[Element], colours: list, rooms: list | None = None) -> list[Element]:
    """Lines wrapped from one text become one; see `text_paragraphs.Paragraphs`. `rooms`: each
    line's free row (left, right) from `text_wrap.room_beside`; without them only looks count."""
    return Paragraphs(lines, colours, rooms).merged()


def text_elements(image: np.ndarray, words: list[Element], line_gap: float, paragraphs: bool = True) -> list[Element]:
    """OCR words to text elements: ink boxes, joined into lines, given line boxes, joined into paragraphs."""
    for word in words:
        word.box = tighten_to_ink(image, word.box)
    lines = merge_lines(words, line_gap)
    for line in lines:
        line.text = without_glyph_ends(line.text)
    colours = [ink_colour(image, line.box) for line in lines]
    rooms = [room_beside(image, line.box) for line in lines]
    lines = as_line_boxes(lines)
    return merge_paragraphs(lines, colours, rooms) if paragraphs else lines
