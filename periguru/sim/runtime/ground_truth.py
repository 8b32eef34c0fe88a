"""The ground truth as a `Screen` of elements (ids in drawing order), for replaying reference
solutions through an actuator and for evaluation-only stages such as the oracle."""

from __future__ import annotations

from ...elements import Element
from ...screen import Screen
from .node import Node


def ground_truth_screen(phone, with_image: bool = False) -> tuple[Screen, dict[int, Node]]:
    """Every ground-truth node as an element; returns the screen and the node of each element id."""
    by_id: dict[int, Node] = {}
    counter = [0]

    def convert(node: Node) -> Element:
        counter[0] += 1
        element = Element(
            id=counter[0],
            cls=node.vins or "View",
            box=node.bounds,
            text=node.text,
            label=node.content_desc,
            source="ground_truth",
        )
        by_id[element.id] = node
        element.children = [convert(child) for child in node.children]
        return element

    roots = [convert(node) for node in phone.hierarchy()]
    screen = Screen(
        image=phone.screenshot() if with_image else None,
        width=phone.width,
        height=phone.height,
        elements=roots,
        order=sorted(by_id),
    )
    return screen, by_id


def element_of(by_id: dict[int, Node], node: Node) -> int:
    for element_id, candidate in by_id.items():
        if candidate is node:
            return element_id
    raise KeyError("the node is not on this screen")
