"""Connected components of the edge map, as boxes with what the classifier needs to know."""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from ...geometry import Box


@dataclass(eq=False)
class Component:
    box: Box
    pieces: list[Box] = field(default_factory=list)  # the connected components merged into it
    inside: list[Component] = field(default_factory=list)
    soft: bool = False  # its outline was seen only over a wide stencil (soft_edges)
    picture: bool = False  # a textured picture set on a plain page (texture)


def components(edges: np.ndarray, min_side: float) -> list[Component]:
    count, _, stats, _ = cv2.connectedComponentsWithStats(edges, connectivity=8)
    found = []
    for x, y, w, h, _ in stats[1:count]:
        if max(w, h) < min_side:
            continue
        box = Box(float(x), float(y), float(x + w), float(y + h))
        found.append(Component(box, [box]))
    return found


def is_separator(box: Box, width: float, thin: float) -> bool:
    """A divider or the edge of a bar: very thin and long, or a thin band across the screen."""
    short, long = min(box.width, box.height), max(box.width, box.height)
    return (short <= thin and long >= 6 * max(short, 1.0)) or (box.width >= 0.85 * width and box.height <= 3 * thin)
