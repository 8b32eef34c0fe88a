"""Flat text buttons: a label in the accent colour with no shape around it ("Read comments",
"Post", a settings action with its icon); not a long coloured line, code, a link or a handle.
It becomes a `TextButton` of Material's size: 40 dp
tall, 12 dp of padding a side, holding its leading icon if it has one."""

from __future__ import annotations

import re

import numpy as np

from ..elements import Element
from ..geometry import Box
from .chrome import dp
from .ocr_boxes import ink_colour

MIN_CHROMA = 40  # grey levels between the strongest and the weakest channel
MIN_SATURATION = 0.2
OVERLINE_MARGIN_DP = 24  # a section's overline starts at the screen's margin (16 dp)
LABEL_WORDS = 4  # a button says what it does in a few words; a longer coloured line is a link or a sentence
# code (syntax colours), addresses, handles and links: coloured, but no button's label
NOT_A_LABEL = re.compile(r"[;{}()=@\[\]|<>_#]|\w\.\w|://")


def accent(colour) -> bool:
    if colour is None:
        return False
    high, low = max(colour), min(colour)
    return high - low >= MIN_CHROMA and (high - low) / max(high, 1.0) >= MIN_SATURATION


def _label_like(text: str, box: Box, unit: float) -> bool:
    """Button labels start with a letter (not "$59.99", "3 of 8") and are not section overlines:
    multi-word capitals ("DAILY LIMITS"), or capitals at the left margin ("NOTIFICATIONS" above
    its settings)."""
    words = text.split()
    overline = text.isupper() and (len(words) > 1 or box.x0 <= OVERLINE_MARGIN_DP * unit)
    short = len(words) <= LABEL_WORDS and not NOT_A_LABEL.search(text)
    return bool(words) and text[0].isalpha() and not overline and short


def _leading_icon(label: Element, elements: list[Element], unit: float) -> Element | None:
    box = label.box
    for e in elements:
        b = e.box
        if (
            e.cls == "Icon"
            and b.height <= 30 * unit
            and 0 <= box.x0 - b.x1 <= 12 * unit
            and abs(b.center.y - box.center.y) <= 6 * unit
        ):
            return e
    return None


def promote_text_buttons(image: np.ndarray, elements: list[Element], size: tuple[int, int]) -> list[Element]:
    unit = dp(size)
    absorbed: set[int] = set()
    blocks = [e for e in elements if e.cls in ("TextButton", "EditText", "CheckedTextView")]
    for label in elements:
        if (
            label.cls != "Text"
            or len(label.text) < 2
            or not _label_like(label.text, label.box, unit)
            or any(b.box.ioa(label.box) >= 0.8 for b in blocks)
            or not accent(ink_colour(image, label.box))
        ):
            continue
        icon = _leading_icon(label, elements, unit)
        left = icon.box.x0 - 10 * unit if icon is not None else label.box.x0 - 12 * unit
        if icon is not None:
            absorbed.add(id(icon))
        middle = label.box.center.y
        label.cls = "TextButton"
        label.box = Box(
            max(0.0, left), middle - 20 * unit, min(float(size[0]), label.box.x1 + 12 * unit), middle + 20 * unit
        )
    return [e for e in elements if id(e) not in absorbed]
