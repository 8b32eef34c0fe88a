"""Pictures people (and multimodal models) look at: element boxes with ids, grids, touch points."""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from .elements import Element
from .geometry import Point

FONT_CANDIDATES = (
    "/usr/share/fonts/truetype/roboto/unhinted/RobotoTTF/Roboto-Bold.ttf",
    "/usr/share/fonts/truetype/roboto/hinted/Roboto-Bold.ttf",
    "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf",
)
PALETTE = [
    (230, 25, 75),
    (60, 140, 60),
    (0, 110, 200),
    (245, 130, 48),
    (145, 30, 180),
    (0, 150, 150),
    (200, 60, 160),
    (120, 100, 0),
]


@lru_cache(maxsize=16)
def label_font(size: int) -> ImageFont.ImageFont:
    for candidate in FONT_CANDIDATES:
        if Path(candidate).exists():
            return ImageFont.truetype(candidate, size)
    return ImageFont.load_default()


def _tag(draw: ImageDraw.ImageDraw, x: float, y: float, text: str, colour, font) -> None:
    left, top, right, bottom = draw.textbbox((x, y), text, font=font)
    draw.rectangle((left - 3, top - 2, right + 3, bottom + 2), fill=colour)
    draw.text((x, y), text, fill=(255, 255, 255), font=font)


def draw_elements(
    image: np.ndarray,
    elements: list[Element],
    leaves_only: bool = False,
    colour_of: Callable[[Element, int], tuple[int, int, int]] | None = None,
) -> np.ndarray:
    """Boxes with their ids, coloured by depth (or by `colour_of(element, depth)`); returns a new RGB array."""
    canvas = Image.fromarray(image).convert("RGB")
    draw = ImageDraw.Draw(canvas)
    scale = max(canvas.width / 1080, 0.4)
    font = label_font(max(int(26 * scale), 10))

    def visit(element: Element, depth: int) -> None:
        colour = colour_of(element, depth) if colour_of else PALETTE[depth % len(PALETTE)]
        if not (leaves_only and element.children):
            draw.rectangle(element.box.rounded(), outline=colour, width=max(int(3 * scale), 1))
            _tag(draw, element.box.x0 + 2, element.box.y0 + 2, str(element.id), colour, font)
        for child in element.children:
            visit(child, depth + 1)

    for root in elements:
        visit(root, 0)
    return np.asarray(canvas)


def draw_grid(image: np.ndarray, columns: int, rows: int) -> np.ndarray:
    canvas = Image.fromarray(image).convert("RGB")
    draw = ImageDraw.Draw(canvas)
    cell_w, cell_h = canvas.width / columns, canvas.height / rows
    font = label_font(max(int(cell_h * 0.22), 10))
    for r in range(rows):
        for c in range(columns):
            x0, y0 = c * cell_w, r * cell_h
            draw.rectangle((x0, y0, x0 + cell_w, y0 + cell_h), outline=(255, 40, 40), width=2)
            _tag(draw, x0 + 4, y0 + 4, str(r * columns + c + 1), (200, 30, 30), font)
    return np.asarray(canvas)


def draw_touch(image: np.ndarray, point: Point | None, end: Point | None = None, caption: str = "") -> np.ndarray:
    """A ring where the action touched, an arrow for a swipe, and a caption at the top."""
    canvas = Image.fromarray(image).convert("RGB")
    draw = ImageDraw.Draw(canvas)
    scale = max(canvas.width / 1080, 0.4)
    radius = 36 * scale
    if point is not None:
        for width, colour in ((int(10 * scale), (255, 255, 255)), (int(6 * scale), (255, 0, 80))):
            draw.ellipse(
                (point.x - radius, point.y - radius, point.x + radius, point.y + radius),
                outline=colour,
                width=max(width, 1),
            )
        if end is not None:
            draw.line((point.x, point.y, end.x, end.y), fill=(255, 0, 80), width=max(int(8 * scale), 2))
            draw.ellipse(
                (end.x - radius / 2, end.y - radius / 2, end.x + radius / 2, end.y + radius / 2), fill=(255, 0, 80)
            )
    if caption:
        font = label_font(max(int(34 * scale), 10))
        _tag(draw, 12 * scale, 12 * scale, caption, (20, 20, 20), font)
    return np.asarray(canvas)
