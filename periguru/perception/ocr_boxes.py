"""Turn OCR engines' quadrilaterals into text elements in the original image's pixels."""

from __future__ import annotations

import re

import cv2
import numpy as np

from ..elements import Element
from ..geometry import Box


def _cjk(ch: str) -> bool:
    return "\u2e80" <= ch <= "\u9fff" or "\uf900" <= ch <= "\ufaff" or "\uff00" <= ch <= "\uffef"


GLYPHS = "<>←→‹›«»×✕☆★•·●○◦▸▾^|"  # what an arrow, a close cross, a star or a bullet reads as
_GLYPH = rf"(?:[{re.escape(GLYPHS)}]+|\.)"  # a lone dot too (not an ellipsis)
_GLYPH_ENDS = re.compile(rf"^{_GLYPH}\s+(?=\S)|(?<=\S)\s+{_GLYPH}$")


# a comma between numbers that is no thousands separator ("4.8.2019,20:50", "Mar 28,2018") lost its space
_DATE_COMMA = re.compile(r"(?<=\d\d),(?=\d)(?!\d{3}(?:\D|$))")


def clean_text(text: str) -> str:
    """Collapse spaces; in Latin text, drop CJK characters: PP-OCR's Chinese dictionary reads
    icon glyphs next to a label as 口, 菲, 文 ... An icon's glyph read at either end of a line
    ("< Back", "× Edit", "ideas .") goes. Separator dots get their spaces back."""
    text = " ".join(str(text).split())
    if sum(ch.isascii() and ch.isalpha() for ch in text) >= 2:
        text = " ".join("".join(ch for ch in text if not _cjk(ch)).split())
    text = _DATE_COMMA.sub(", ", without_glyph_ends(text))
    return re.sub(r"\s*·\s*", " · ", text).strip()


def without_glyph_ends(text: str) -> str:
    """A line's text without an icon's glyph read at either end."""
    return _GLYPH_ENDS.sub("", text) if any(ch.isalnum() for ch in text) else text


MAX_SLANT_DEG = 12.0  # a screen sets its text level; a line at an angle is drawn in a picture (a map's streets)


def upright(points) -> bool:
    """Whether a detected text quadrilateral (top-left, top-right, bottom-right, bottom-left) runs level."""
    quad = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    if len(quad) < 2:
        return True
    dx, dy = quad[1] - quad[0]
    return abs(np.degrees(np.arctan2(dy, dx))) <= MAX_SLANT_DEG


def text_element(points, text: str, score: float, source: str, offset=(0, 0)) -> Element | None:
    quad = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    x0, y0 = quad.min(axis=0)
    x1, y1 = quad.max(axis=0)
    text = clean_text(text)
    if not text or x1 <= x0 or y1 <= y0:
        return None
    dx, dy = offset
    return Element(
        0,
        "Text",
        Box(float(x0) + dx, float(y0) + dy, float(x1) + dx, float(y1) + dy),
        text=text,
        score=float(score),
        source=source,
    )


INK_STEP = 48  # grey levels between ink and the background around it


def _ink(image: np.ndarray, box: Box):
    """(x0, y0, crop, ink mask) for a box; the background is the colour along the box's border."""
    x0, y0, x1, y1 = (int(v) for v in box.clipped(image.shape[1], image.shape[0]).rounded())
    crop = image[y0:y1, x0:x1].astype(np.int16)
    if crop.shape[0] < 3 or crop.shape[1] < 3:
        return x0, y0, crop, None
    border = np.concatenate([crop[0], crop[-1], crop[:, 0], crop[:, -1]])
    background = np.median(border, axis=0)
    return x0, y0, crop, np.abs(crop - background).max(axis=2) >= INK_STEP


def _own_ink(ink: np.ndarray) -> np.ndarray:
    """The ink of the line the box was found for: where lines are set close, a detector's box
    takes in the descenders of the line above and the ascenders (and i-dots) of the line below.
    Every letter of the box's own line crosses the box's middle; what does not and comes in
    through the top or bottom edge, or lies wholly below the line's letters, or well above
    them (farther than an i-dot or an accent), goes."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(ink.astype(np.uint8), connectivity=8)
    if count <= 2:
        return ink
    height = ink.shape[0]
    top, bottom = stats[1:, cv2.CC_STAT_TOP], stats[1:, cv2.CC_STAT_TOP] + stats[1:, cv2.CC_STAT_HEIGHT]
    in_middle = (top < int(np.ceil(height * 0.6))) & (bottom > int(height * 0.4))
    if not in_middle.any():
        return ink
    line_top, line_bottom = top[in_middle].min(), bottom[in_middle].max()
    reach = 0.5 * (line_bottom - line_top)  # how far above its letters an accent or a dot sits
    foreign = ~in_middle & ((top == 0) | (bottom == height) | (top >= line_bottom) | (bottom < line_top - reach))
    if not foreign.any():
        return ink
    return ink & ~np.isin(labels, np.flatnonzero(foreign) + 1)


def tighten_to_ink(image: np.ndarray, box: Box) -> Box:
    """Shrink a text box to the ink of its own line."""
    x0, y0, _, ink = _ink(image, box)
    if ink is None:
        return box
    ink = _own_ink(ink)
    rows, cols = np.flatnonzero(ink.any(axis=1)), np.flatnonzero(ink.any(axis=0))
    if rows.size == 0 or cols.size == 0:
        return box
    return Box(float(x0 + cols[0]), float(y0 + rows[0]), float(x0 + cols[-1] + 1), float(y0 + rows[-1] + 1))


def ink_colour(image: np.ndarray, box: Box) -> tuple[float, float, float] | None:
    _, _, crop, ink = _ink(image, box)
    if ink is None or not ink.any():
        return None
    return tuple(float(v) for v in np.median(crop[ink], axis=0))
