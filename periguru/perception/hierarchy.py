"""Parent and child by geometry: an element nests in the smallest container that holds most of it."""

from __future__ import annotations

from ..elements import Element

NEST_IOA = 0.8  # intersection over the child's area, as the paper's reference code uses
PARENT_CLASSES = (
    "Keyboard",
    "Modal",
    "Drawer",
    "BackgroundImage",
    "UpperTaskBar",
    "List",
    "ListItem",
    "Image",
    "TextButton",
    "EditText",
    "CheckedTextView",
)
# between two boxes of the same size, the container that is more of a container is the parent
_RANK = {cls: rank for rank, cls in enumerate(reversed(PARENT_CLASSES))}


def flatten(elements: list[Element]) -> list[Element]:
    """Every element of the given trees once, children lists emptied."""
    flat, seen = [], set()
    for root in elements:
        for element in root.walk():
            if id(element) not in seen:
                seen.add(id(element))
                flat.append(element)
    for element in flat:
        element.children = []
    return flat


def _size_key(element: Element) -> tuple[float, int]:
    return element.box.area, _RANK.get(element.cls, -1)


def build_tree(elements: list[Element], nest_ioa: float = NEST_IOA) -> list[Element]:
    """Return the roots; each element becomes the child of its smallest eligible container."""
    flat = flatten(elements)
    containers = sorted((e for e in flat if e.cls in PARENT_CLASSES), key=_size_key)
    roots = []
    for element in flat:
        key = _size_key(element)
        parent = next(
            (c for c in containers if c is not element and _size_key(c) > key and c.box.ioa(element.box) >= nest_ioa),
            None,
        )
        (parent.children if parent is not None else roots).append(element)
    return roots
