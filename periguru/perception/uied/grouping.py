"""Merging the pieces of one thing (strokes of an icon, letters of a word) and nesting things."""

from __future__ import annotations

from ...geometry import Box
from .components import Component


def _near(a: Box, b: Box, gap: float) -> bool:
    dx = max(a.x0, b.x0) - min(a.x1, b.x1)
    dy = max(a.y0, b.y0) - min(a.y1, b.y1)
    return dx <= gap and dy <= gap


def _one_inside_other(a: Box, b: Box) -> bool:
    return a.ioa(b) > 0.9 or b.ioa(a) > 0.9


def merge_pieces(parts: list[Component], gap: float, max_side: float) -> list[Component]:
    """Union small components closer than `gap` (neither holding the other); large ones stay as they are."""
    small = sorted((c for c in parts if max(c.box.width, c.box.height) <= max_side), key=lambda c: c.box.x0)
    large = [c for c in parts if max(c.box.width, c.box.height) > max_side]
    parent = list(range(len(small)))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, a in enumerate(small):  # sweep in x: only boxes starting before a's end (+gap) can touch it
        for j in range(i + 1, len(small)):
            b = small[j]
            if b.box.x0 > a.box.x1 + gap:
                break
            if _near(a.box, b.box, gap) and not _one_inside_other(a.box, b.box):
                parent[root(j)] = root(i)
    groups: dict[int, Component] = {}
    for i, comp in enumerate(small):
        r = root(i)
        if r not in groups:
            groups[r] = Component(comp.box, list(comp.pieces))
        else:
            groups[r].box = groups[r].box.union(comp.box)
            groups[r].pieces.extend(comp.pieces)
    return large + list(groups.values())


def nest(parts: list[Component], holds: float = 0.9) -> list[Component]:
    """Each component goes inside the smallest component whose box holds it; return the top level."""
    ordered = sorted(parts, key=lambda c: c.box.area)
    for comp in ordered:
        comp.inside = []
    top = []
    for i, comp in enumerate(ordered):
        parent = next(
            (p for p in ordered[i + 1 :] if p.box.area > comp.box.area and p.box.ioa(comp.box) >= holds), None
        )
        (parent.inside if parent else top).append(comp)
    return top
