"""Page indicators: a short row of small dots (one of them maybe a wider pill), evenly spaced."""

from __future__ import annotations

from statistics import median

from ...geometry import Box
from .components import Component

MIN_DOTS = 3


def _dot(comp: Component, max_side: float) -> bool:
    """A dot, or the wider pill that marks the current page."""
    box = comp.box
    return 0.25 * max_side <= box.height <= max_side and 0.6 <= box.width / max(box.height, 1.0) <= 3.2


def page_indicators(parts: list[Component], max_side: float, pad: float) -> tuple[list[Component], list[Component]]:
    """(indicators, the other parts): each indicator is one component spanning its dots."""
    dots = sorted((c for c in parts if _dot(c, max_side)), key=lambda c: (c.box.center.y, c.box.x0))
    rows: list[list[Component]] = []
    for dot in dots:
        row = next(
            (
                r
                for r in rows
                if abs(r[-1].box.center.y - dot.box.center.y) <= 0.25 * dot.box.height
                and abs(r[-1].box.height - dot.box.height) <= 0.3 * dot.box.height
            ),
            None,
        )
        (row.append(dot) if row else rows.append([dot]))
    found, used = [], set()
    for row in rows:
        row.sort(key=lambda c: c.box.x0)
        run = [row[0]]
        for dot in row[1:] + [None]:
            size = median(c.box.height for c in run)
            if dot is not None and 0.4 * size <= dot.box.x0 - run[-1].box.x1 <= 2.0 * size:
                run.append(dot)
                continue
            gaps = [b.box.x0 - a.box.x1 for a, b in zip(run, run[1:])]
            if len(run) >= MIN_DOTS and max(gaps) - min(gaps) <= 0.35 * size:
                box = Box.union_all(c.box for c in run)
                box = Box(box.x0 - pad, box.y0 - pad, box.x1 + pad, box.y1 + pad)
                found.append(Component(box, [c.box for c in run]))
                used.update(id(c) for c in run)
            run = [dot] if dot is not None else []
    return found, [c for c in parts if id(c) not in used]
