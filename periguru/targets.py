"""What a prompt's ids address: the screen's elements, or the cells of a grid over the screenshot.

A formatter says which in `PromptParts.targets`; the agent turns the reply's targets into what an
actuator touches with `resolve` (the one place an element id is checked), and backends read the same
structure instead of the prompt's text.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from .actions import GRID_AREAS, Action, Cell, LongPress, Scroll, Tap
from .errors import BadTargetError
from .geometry import Box, Point
from .screen import Screen

# Where each sub-area of a grid cell sits, as fractions of the cell's width and height.
AREA_OFFSETS = {
    "center": (0.5, 0.5),
    "top-left": (0.25, 0.25),
    "top": (0.5, 0.25),
    "top-right": (0.75, 0.25),
    "left": (0.25, 0.5),
    "right": (0.75, 0.5),
    "bottom-left": (0.25, 0.75),
    "bottom": (0.5, 0.75),
    "bottom-right": (0.75, 0.75),
}
assert set(AREA_OFFSETS) == set(GRID_AREAS)


def checked(action: Action, screen: Screen) -> Action:
    """The action as it is, once every element id it names is on the screen (NoElementError if not)
    and every point lies on the screenshot (BadTargetError if not: never a touch somewhere else)."""
    target = getattr(action, "target", None)
    if isinstance(action, (Tap, LongPress, Scroll)) and isinstance(target, int):
        screen.element(target)
    if isinstance(target, Point):
        point_on_screen(target, screen.width, screen.height)
    return action


def point_on_screen(point: Point, width: float, height: float) -> Point:
    """The point itself when it lies on a `width` × `height` screen, else BadTargetError (a size of 0
    is unknown: only finiteness and sign are checked)."""
    x, y = point.x, point.y
    inside = math.isfinite(x) and math.isfinite(y) and x >= 0 and y >= 0
    if not inside or (width and x >= width) or (height and y >= height):
        raise BadTargetError(
            f"the point ({x:.6g}, {y:.6g}) is not on the screen: x must be 0 to "
            f"{width:g} and y 0 to {height:g} pixels (or tap an element by its id)"
        )
    return point


def touch_point(target: object, screen: Screen) -> Point:
    """Where an actuator touches for a resolved target, in the screenshot's pixels: an element's
    centre, or a point that lies on the screen. A grid cell must have been resolved first."""
    if isinstance(target, Cell):
        raise BadTargetError(
            "a grid cell is not something an actuator can touch: the grid formatter must turn "
            f"cell {target.index} into a point first"
        )
    if isinstance(target, Point):
        return point_on_screen(target, screen.width, screen.height)
    if isinstance(target, bool) or not isinstance(target, int):
        raise BadTargetError(f"cannot touch {target!r}: give an element id")
    return screen.element(target).box.center


@dataclass(frozen=True)
class ElementTargets:
    """Ids are the numbers of the perceived screen's elements (the default)."""

    def resolve(self, action: Action, screen: Screen) -> Action:
        return checked(action, screen)


@dataclass(frozen=True)
class GridTargets:
    """Ids are the cells of a grid of `rows` × `columns` over a `width` × `height` screenshot,
    numbered from 1, left to right and top to bottom; a cell may name one of nine sub-areas."""

    rows: int
    columns: int
    width: float
    height: float

    def __post_init__(self) -> None:
        if self.rows < 1 or self.columns < 1:
            raise ValueError(f"a grid needs at least one row and one column, not {self.rows} × {self.columns}")

    @property
    def cells(self) -> int:
        return self.rows * self.columns

    def box_of(self, index: int) -> Box:
        """The cell's box in screenshot pixels; BadTargetError for a number outside the grid."""
        if not 1 <= index <= self.cells:
            raise BadTargetError(f"there is no grid cell {index}: cells are 1 to {self.cells}")
        row, column = divmod(index - 1, self.columns)
        cell_w, cell_h = self.width / self.columns, self.height / self.rows
        return Box(column * cell_w, row * cell_h, (column + 1) * cell_w, (row + 1) * cell_h)

    def point_of(self, cell: Cell) -> Point:
        if not 1 <= cell.index <= self.cells:
            raise BadTargetError(f"there is no grid cell {cell.index}: cells are 1 to {self.cells}")
        row, column = divmod(cell.index - 1, self.columns)
        fx, fy = AREA_OFFSETS[cell.area]
        cell_w, cell_h = self.width / self.columns, self.height / self.rows
        return Point((column + fx) * cell_w, (row + fy) * cell_h)

    def resolve(self, action: Action, screen: Screen) -> Action:
        """Cells (and bare numbers, which are cells here) become points on the screenshot; a
        scroll's target stays an element id."""
        if isinstance(action, (Tap, LongPress)):
            target = action.target
            if isinstance(target, int):
                target = Cell(target)
            if isinstance(target, Cell):
                return replace(action, target=self.point_of(target))
        return checked(action, screen)


Targets = ElementTargets | GridTargets
