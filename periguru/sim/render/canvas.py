"""What layout produces: draw operations, ground-truth nodes and touch targets, in drawing order.

Layout code writes into a `Canvas`; the painter turns its operations into pixels. Clipping (a
scrolled body, a horizontal list) is a stack: every operation and node remembers the clip in force.
"""

from __future__ import annotations

from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass, field

from ...geometry import Box
from ..runtime.node import Node
from .icons import icon_char

RGB = tuple[int, int, int]


@dataclass(slots=True)
class Rect:
    box: Box
    color: RGB
    radius: float = 0.0
    alpha: float = 1.0
    outline: RGB | None = None
    outline_width: float = 0.0
    corners: tuple = (True, True, True, True)  # top-left, top-right, bottom-right, bottom-left
    clip: Box | None = None


@dataclass(slots=True)
class TextOp:
    x: float
    y: float
    lines: tuple
    family: str
    weight: str
    size: int
    line_height: float
    color: RGB
    width: float = 0.0
    align: str = "left"
    clip: Box | None = None


@dataclass(slots=True)
class IconOp:
    box: Box
    name: str
    color: RGB
    clip: Box | None = None


@dataclass(slots=True)
class ImageOp:
    box: Box
    image: str
    shape: str = "rect"
    radius: float = 0.0
    clip: Box | None = None


@dataclass(slots=True)
class ShapeOp:
    """A polygon or an ellipse outline / fill (navigation-bar symbols, radio dots, shadows)."""

    kind: str  # polygon | ellipse
    points: tuple
    color: RGB
    width: float = 0.0  # 0 = filled
    clip: Box | None = None


@dataclass
class ScrollArea:
    key: str
    viewport: Box
    axis: str  # "y" or "x"
    extent: float  # content length along the axis
    offset: float
    kind: str = "scroll"  # scroll | carousel
    pages: int = 0
    var: str | None = None

    @property
    def max_offset(self) -> float:
        size = self.viewport.height if self.axis == "y" else self.viewport.width
        return max(0.0, self.extent - size)


@dataclass
class Target:
    """A region that takes touches, in drawing order. A blocker has no handler but stops touches."""

    box: Box
    on_tap: Callable | None = None
    on_long_press: Callable | None = None
    node: Node | None = None


@dataclass
class Canvas:
    width: int
    height: int
    ops: list = field(default_factory=list)
    roots: list[Node] = field(default_factory=list)
    targets: list[Target] = field(default_factory=list)
    scroll_areas: list[ScrollArea] = field(default_factory=list)
    _clips: list[Box] = field(default_factory=list)
    _parents: list[Node] = field(default_factory=list)

    @property
    def clip(self) -> Box | None:
        return self._clips[-1] if self._clips else None

    def visible(self, box: Box) -> bool:
        clip = self.clip
        if clip is None:
            return box.x1 > 0 and box.y1 > 0 and box.x0 < self.width and box.y0 < self.height
        return box.x1 > clip.x0 and box.x0 < clip.x1 and box.y1 > clip.y0 and box.y0 < clip.y1

    @contextmanager
    def clipped(self, box: Box):
        outer = self.clip
        if outer is not None:
            x0, y0 = max(box.x0, outer.x0), max(box.y0, outer.y0)
            box = Box(x0, y0, max(x0, min(box.x1, outer.x1)), max(y0, min(box.y1, outer.y1)))
        self._clips.append(box)
        try:
            yield box
        finally:
            self._clips.pop()

    # ------------------------------------------------------------------ drawing
    def add(self, op) -> None:
        box = op.box if hasattr(op, "box") else None
        if box is not None and not self.visible(box):
            return
        op.clip = self.clip
        self.ops.append(op)

    def rect(self, box: Box, color: RGB, radius: float = 0.0, **kwargs) -> None:
        self.add(Rect(box, color, radius, **kwargs))

    def text(self, op: TextOp) -> None:
        height = op.line_height * len(op.lines)
        if self.visible(Box(op.x, op.y, op.x + max(op.width, 1), op.y + max(height, 1))):
            op.clip = self.clip
            self.ops.append(op)

    def icon(self, box: Box, name: str, color: RGB) -> None:
        icon_char(name)  # an unknown name (from a template) fails here, while the screen is laid out
        self.add(IconOp(box, name, color))

    def image(self, box: Box, image: str, shape: str = "rect", radius: float = 0.0) -> None:
        self.add(ImageOp(box, image, shape, radius))

    def shape(self, kind: str, points: tuple, color: RGB, width: float = 0.0) -> None:
        self.ops.append(ShapeOp(kind, points, color, width, self.clip))

    def mark(self) -> int:
        return len(self.ops)

    def insert(self, at: int, op) -> None:
        """Draw `op` under what was drawn since `mark()` (a background sized after its content)."""
        box = getattr(op, "box", None)
        if box is not None and not self.visible(box):
            return
        op.clip = self.clip
        self.ops.insert(at, op)

    # ------------------------------------------------------------------ nodes and touches
    def node(self, node: Node) -> Node:
        node.clip = self.clip
        (self._parents[-1].children if self._parents else self.roots).append(node)
        return node

    @contextmanager
    def parent(self, node: Node):
        self._parents.append(node)
        try:
            yield node
        finally:
            self._parents.pop()

    def target(self, box: Box, on_tap=None, on_long_press=None, node: Node | None = None) -> None:
        clip = self.clip
        if clip is not None:
            x0, y0 = max(box.x0, clip.x0), max(box.y0, clip.y0)
            x1, y1 = min(box.x1, clip.x1), min(box.y1, clip.y1)
            if x1 <= x0 or y1 <= y0:
                return
            box = Box(x0, y0, x1, y1)
        self.targets.append(Target(box, on_tap, on_long_press, node))

    def blocker(self, box: Box) -> None:
        self.target(box)


def finish_nodes(roots: list[Node], width: int, height: int) -> list[Node]:
    """Clip every node to its clip and the screen; drop nodes that are not visible at all."""
    screen = Box(0, 0, width, height)
    out = []
    for node in roots:
        clip = node.clip or screen
        x0, y0 = max(node.bounds.x0, clip.x0, 0), max(node.bounds.y0, clip.y0, 0)
        x1, y1 = min(node.bounds.x1, clip.x1, width), min(node.bounds.y1, clip.y1, height)
        if x1 - x0 < 1 or y1 - y0 < 1:
            continue
        node.full = node.bounds
        node.bounds = Box(round(x0), round(y0), round(x1), round(y1))
        node.children = finish_nodes(node.children, width, height)
        out.append(node)
    return out
