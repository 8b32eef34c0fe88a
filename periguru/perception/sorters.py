"""Sorters `xycut` (recursive XY-cut, the paper's reading order) and `rows` (lines, then left to right).

Both nest elements by geometry first, then order every parent's children. The arranged tree is the
reading order: a depth-first walk of it reads the screen (the pipeline numbers the ids that way)."""

from __future__ import annotations

from .. import hookimpl
from ..elements import Element
from ..geometry import Box
from .hierarchy import NEST_IOA, build_tree
from .xycut import xy_cut_order


def _order_tree(nodes: list[Element], order_boxes) -> list[Element]:
    ordered = [nodes[i] for i in order_boxes([n.box for n in nodes])]
    for node in ordered:
        node.children = _order_tree(node.children, order_boxes)
    return ordered


def _arranged(elements: list[Element], nest_ioa: float, order_boxes) -> list[Element]:
    return _order_tree(build_tree(elements, nest_ioa), order_boxes)


class XyCutSorter:
    def __init__(self, nest_ioa: float = NEST_IOA):
        self.nest_ioa = nest_ioa

    def arrange(self, elements: list[Element], size: tuple[int, int]) -> list[Element]:
        return _arranged(elements, self.nest_ioa, xy_cut_order)


def rows_order(boxes: list[Box]) -> list[int]:
    """Lines top to bottom (a box joins a line while its centre is above the bottom of the line's
    first box), each read left to right."""
    lines: list[list[int]] = []
    bottom = None
    for i in sorted(range(len(boxes)), key=lambda i: (boxes[i].y0, boxes[i].x0)):
        if bottom is None or boxes[i].center.y > bottom:
            lines.append([i])
            bottom = boxes[i].y1
        else:
            lines[-1].append(i)
    return [i for line in lines for i in sorted(line, key=lambda i: (boxes[i].x0, boxes[i].y0))]


class RowsSorter:
    def __init__(self, nest_ioa: float = NEST_IOA):
        self.nest_ioa = nest_ioa

    def arrange(self, elements: list[Element], size: tuple[int, int]) -> list[Element]:
        return _arranged(elements, self.nest_ioa, rows_order)


@hookimpl
def register_sorters(register):
    register("xycut", XyCutSorter)
    register("rows", RowsSorter)
