"""Icons glued to a text line: OCR's line box often takes in the icon just before a label (a
flag before a country, a setting's icon, an app's logo before its name) or just after it, without
reading it as a character. An icon the detector found at one end of the line, with a gap wider
than a space between it and the line's letters, stays an icon, and the line starts (or ends)
at its letters."""

from __future__ import annotations

import numpy as np

from ..elements import Element
from ..geometry import Box
from .ocr_boxes import INK_STEP

END_REACH = 0.3  # line heights: an icon at the line's end starts (or ends) this close to it
ICON_GAP = 0.3  # line heights (~0.45 em): wider than a space between words, closer than a label's icon
ICON_CLASSES = ("Icon", "Image")


def _ink_columns(image: np.ndarray, box: Box) -> np.ndarray | None:
    """Which columns of the box hold ink (differ from the box's border colour)."""
    x0, y0, x1, y1 = (int(v) for v in box.clipped(image.shape[1], image.shape[0]).rounded())
    crop = image[y0:y1, x0:x1].astype(np.int16)
    if crop.shape[0] < 3 or crop.shape[1] < 3:
        return None
    border = np.concatenate([crop[0], crop[-1], crop[:, 0], crop[:, -1]])
    return (np.abs(crop - np.median(border, axis=0)).max(axis=2) >= INK_STEP).any(axis=0)


def _at_an_end(icon: Box, line: Box) -> int:
    """-1: the icon is at the line's start, 1: at its end, 0: neither (or it is the whole line)."""
    reach = END_REACH * line.height
    if not (line.y0 <= icon.center.y <= line.y1 and icon.height >= 0.4 * line.height):
        return 0
    if icon.width >= 0.6 * line.width:
        return 0
    if abs(icon.x0 - line.x0) <= reach and icon.x1 < line.x1:
        return -1
    if abs(icon.x1 - line.x1) <= reach and icon.x0 > line.x0:
        return 1
    return 0


def _letters_from(image: np.ndarray, line: Box, icon: Box, end: int) -> Box | None:
    """The line's box without the icon, when a gap wider than ICON_GAP line heights parts them."""
    columns = _ink_columns(image, line)
    if columns is None:
        return None
    x0 = int(line.clipped(image.shape[1], image.shape[0]).rounded()[0])
    gap = ICON_GAP * line.height
    if end < 0:
        after = np.flatnonzero(columns[max(0, int(icon.x1) - x0) :])
        if after.size == 0 or after[0] < gap:
            return None
        return Box(float(max(0, int(icon.x1) - x0) + after[0] + x0), line.y0, line.x1, line.y1)
    before = np.flatnonzero(columns[: max(0, int(icon.x0) - x0)])
    if before.size == 0 or (int(icon.x0) - x0) - (before[-1] + 1) < gap:
        return None
    return Box(line.x0, line.y0, float(before[-1] + 1 + x0), line.y1)


def unglued(image: np.ndarray, texts: list[Element], widgets: list[Element]) -> list[Element]:
    """`texts` with the icons of `widgets` glued at their ends cut off (their boxes shrink; the
    widgets stay as they are, no longer inside a line)."""
    for text in texts:
        for widget in widgets:
            end = _at_an_end(widget.box, text.box) if widget.cls in ICON_CLASSES else 0
            letters = _letters_from(image, text.box, widget.box, end) if end else None
            if letters is not None and letters.width >= text.box.height:
                text.box = letters
                head, _, rest = text.text.partition(" ")
                if end < 0 and rest and len(head) == 1 and not head.isdigit():
                    text.text = rest  # the icon read as a letter ("X Edit device")
    return texts
