"""One picture for a whole screen's icons: each crop (with a little of what surrounds it) scaled into
a cell of a grid, its number written above it, so that one request to a multimodal model can name
every icon by its number."""

from __future__ import annotations

import math

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from periguru.geometry import Box

CELL = 96  # pixels of each icon's square in the sheet
CAPTION = 22  # pixels of the number's strip above it
GAP = 8
MARGIN = 0.15  # of the box's long side, kept around each icon


def icon_crop(image: np.ndarray, box: Box) -> np.ndarray:
    """The icon's box and a margin, clipped to the image; empty when the box lies outside it."""
    height, width = image.shape[:2]
    if box.x1 <= 0 or box.y1 <= 0 or box.x0 >= width or box.y0 >= height or box.width <= 0 or box.height <= 0:
        return np.zeros((0, 0, 3), np.uint8)
    pad = MARGIN * max(box.width, box.height)
    x0, y0 = max(0, math.floor(box.x0 - pad)), max(0, math.floor(box.y0 - pad))
    x1, y1 = min(width, max(x0 + 1, math.ceil(box.x1 + pad))), min(height, max(y0 + 1, math.ceil(box.y1 + pad)))
    crop = image[y0:y1, x0:x1]
    return crop if crop.ndim == 3 else np.repeat(crop[:, :, None], 3, axis=2)


def _fitted(crop: np.ndarray) -> Image.Image:
    picture = Image.fromarray(np.ascontiguousarray(crop[:, :, :3].astype(np.uint8)))
    scale = CELL / max(picture.size)
    size = (max(1, round(picture.width * scale)), max(1, round(picture.height * scale)))
    return picture.resize(size, Image.LANCZOS)


def icon_sheet(crops: list[np.ndarray]) -> np.ndarray:
    """An RGB grid of the crops, numbered 1..n left to right, top to bottom, on grey."""
    if not crops:
        raise ValueError("icon_sheet needs at least one crop")
    columns = math.ceil(math.sqrt(len(crops)))
    rows = math.ceil(len(crops) / columns)
    step_x, step_y = CELL + GAP, CELL + CAPTION + GAP
    sheet = Image.new("RGB", (GAP + columns * step_x, GAP + rows * step_y), (128, 128, 128))
    draw, font = ImageDraw.Draw(sheet), ImageFont.load_default(size=CAPTION - 4)
    for k, crop in enumerate(crops):
        x, y = GAP + (k % columns) * step_x, GAP + (k // columns) * step_y
        draw.rectangle((x, y, x + CELL - 1, y + CAPTION - 2), fill=(255, 255, 255))
        draw.text((x + 4, y + 1), str(k + 1), fill=(0, 0, 0), font=font)
        picture = _fitted(crop)
        top = y + CAPTION
        sheet.paste(picture, (x + (CELL - picture.width) // 2, top + (CELL - picture.height) // 2))
    return np.asarray(sheet)
