"""The AppAgent grid baseline: a numbered grid over the screenshot; targets are cells + sub-areas."""
from __future__ import annotations

from dataclasses import replace

from .. import hookimpl
from ..actions import GRID_AREAS, Action, Cell, LongPress, Tap
from ..annotate import draw_grid
from ..episode import Step
from ..errors import PeriguruError
from ..geometry import Point
from ..screen import Screen
from ..stages import PromptParts

AREA_OFFSETS = {
    "center": (0.5, 0.5), "top-left": (0.25, 0.25), "top": (0.5, 0.25), "top-right": (0.75, 0.25),
    "left": (0.25, 0.5), "right": (0.75, 0.5), "bottom-left": (0.25, 0.75), "bottom": (0.5, 0.75),
    "bottom-right": (0.75, 0.75),
}
assert set(AREA_OFFSETS) == set(GRID_AREAS)


class GridFormatter:
    def __init__(self, columns: int = 6):
        if columns < 1:
            raise ValueError("the grid needs at least one column")
        self.columns = columns

    def shape(self, screen: Screen) -> tuple[int, int]:
        cell = screen.width / self.columns
        return self.columns, max(1, round(screen.height / cell))

    def render(self, screen: Screen, history: list[Step]) -> PromptParts:
        columns, rows = self.shape(screen)
        image = draw_grid(screen.image, columns, rows) if screen.image is not None else None
        text = (f"The screenshot is covered by a grid of {rows} rows and {columns} columns; cells are "
                f"numbered 1 to {rows * columns} from left to right, top to bottom.")
        legend = ("Here id is a grid cell number; to touch part of a cell, add a sub-area: "
                  'Tap(12, "top-left"). Sub-areas: ' + ", ".join(GRID_AREAS) + ".")
        return PromptParts(screen_text=text, image=image, legend=legend)

    def point_of(self, cell: Cell, screen: Screen) -> Point:
        columns, rows = self.shape(screen)
        if not 1 <= cell.index <= columns * rows:
            raise PeriguruError(f"there is no grid cell {cell.index}: cells are 1 to {columns * rows}")
        row, column = divmod(cell.index - 1, columns)
        fx, fy = AREA_OFFSETS[cell.area]
        cell_w, cell_h = screen.width / columns, screen.height / rows
        return Point((column + fx) * cell_w, (row + fy) * cell_h)

    def resolve(self, action: Action, screen: Screen) -> Action:
        """Cells (and bare numbers, which are cells here) become points on the screenshot."""
        if isinstance(action, (Tap, LongPress)):
            target = action.target
            if isinstance(target, int):
                target = Cell(target)
            if isinstance(target, Cell):
                return replace(action, target=self.point_of(target, screen))
        return action


@hookimpl
def register_formatters(register):
    register("grid", GridFormatter)
