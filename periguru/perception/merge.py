"""Combine detected widgets and OCR text lines into one flat list of elements."""
from __future__ import annotations

from ..elements import Element

TEXT_INSIDE_WIDGET = 0.8
DUPLICATE_IOU = 0.9


def merge_text_and_widgets(widgets: list[Element], texts: list[Element],
                           size: tuple[int, int]) -> list[Element]:
    """Text that lies inside a text-bearing widget becomes that widget's text; widgets that are
    really text (a detector box around a word) give way to the OCR line; the rest stand alone."""
    merged: list[Element] = []
    used_texts: set[int] = set()
    for widget in widgets:
        inside = [i for i, t in enumerate(texts) if widget.box.ioa(t.box) >= TEXT_INSIDE_WIDGET]
        if widget.cls in ("TextButton", "EditText", "CheckedTextView") and inside:
            ordered = sorted(inside, key=lambda i: (texts[i].box.y0, texts[i].box.x0))
            widget.text = widget.text or " ".join(texts[i].text for i in ordered)
            used_texts.update(inside)
        elif widget.cls == "Text":
            continue
        merged.append(widget)
    for i, text in enumerate(texts):
        if i in used_texts:
            continue
        if any(text.box.iou(m.box) > DUPLICATE_IOU and m.cls == "Text" for m in merged):
            continue
        merged.append(text)
    return merged
