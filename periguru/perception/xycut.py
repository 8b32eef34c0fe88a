"""Recursive XY-cut: split a set of boxes at the widest empty band, rows first, then columns."""

from __future__ import annotations

from ..geometry import Box

SHRINK = 0.1  # boxes lose this share of their size on each side: loose boxes may touch and still cut


def _core(box: Box) -> tuple[float, float, float, float]:
    dx, dy = box.width * SHRINK, box.height * SHRINK
    return box.x0 + dx, box.y0 + dy, box.x1 - dx, box.y1 - dy


def _split(items: list[int], cores, axis: int) -> list[list[int]]:
    """Groups of items separated by gaps along one axis (0: x, 1: y), in increasing order."""
    lo, hi = axis, axis + 2
    ordered = sorted(items, key=lambda i: (cores[i][lo], cores[i][hi]))
    groups, reach = [], None
    for i in ordered:
        if reach is None or cores[i][lo] > reach:
            groups.append([i])
            reach = cores[i][hi]
        else:
            groups[-1].append(i)
            reach = max(reach, cores[i][hi])
    return groups


def xy_cut_order(boxes: list[Box]) -> list[int]:
    """Indices of the boxes in reading order: top to bottom, and left to right inside a row."""
    cores = [_core(b) for b in boxes]

    def cut(items: list[int], axis: int, failed_other: bool) -> list[int]:
        if len(items) <= 1:
            return list(items)
        groups = _split(items, cores, axis)
        if len(groups) == 1:
            if failed_other:  # neither direction cuts: overlapping boxes, read them like text
                return sorted(items, key=lambda i: (boxes[i].y0, boxes[i].x0))
            return cut(items, 1 - axis, True)
        return [i for group in groups for i in cut(group, 1 - axis, False)]

    return cut(list(range(len(boxes))), 1, False)
