"""The AppAgent grid baseline: a numbered grid over the screenshot; targets are cells + sub-areas."""

from __future__ import annotations

from .. import hookimpl
from ..actions import GRID_AREAS
from ..annotate import draw_grid
from ..episode import Step
from ..screen import Screen
from ..stages import PromptParts
from ..targets import GridTargets


class GridFormatter:
    def __init__(self, columns: int = 6):
        if columns < 1:
            raise ValueError("the grid needs at least one column")
        self.columns = columns

    def grid(self, screen: Screen) -> GridTargets:
        """Square cells: `columns` across, as many rows as fit the screen's height."""
        cell = screen.width / self.columns
        return GridTargets(
            rows=max(1, round(screen.height / cell)), columns=self.columns, width=screen.width, height=screen.height
        )

    def render(self, screen: Screen, history: list[Step]) -> PromptParts:
        grid = self.grid(screen)
        image = draw_grid(screen.image, grid.columns, grid.rows) if screen.image is not None else None
        text = (
            f"The screenshot is covered by a grid of {grid.rows} rows and {grid.columns} columns; cells are "
            f"numbered 1 to {grid.cells} from left to right, top to bottom."
        )
        legend = (
            "Here id is a grid cell number; to touch part of a cell, add a sub-area: "
            'Tap(12, "top-left"). Sub-areas: ' + ", ".join(GRID_AREAS) + "."
        )
        return PromptParts(screen_text=text, image=image, legend=legend, targets=grid)


@hookimpl
def register_formatters(register):
    register("grid", GridFormatter)
