"""Classes that stages pass to one another but no screen may show."""

from __future__ import annotations

from ..elements import Element

BLOCK = "Block"  # a card holding other things (the detector's hint to list grouping)
HINTS = (BLOCK,)


def without_hints(elements: list[Element]) -> list[Element]:
    return [e for e in elements if e.cls not in HINTS]
