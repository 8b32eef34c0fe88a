"""Glyphs of another icon family drawn as `glyphs.py` draws Material Icons: the same theme colours,
sizes, containers, badges and detector-like boxes, only the glyph comes from that family's font,
its ink fitted to the share of the square a Material glyph fills."""

from __future__ import annotations

import random
from functools import lru_cache

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ...sim.render.painter import Painter
from .families import FamilyGlyph
from .glyphs import glyph_crop

INK_SHARE = 20 / 24  # a Material glyph's ink spans 20 of its 24 dp


@lru_cache(maxsize=64)
def _font(path: str, size: int) -> ImageFont.FreeTypeFont:
    return ImageFont.truetype(path, max(4, size))


def glyph_mask(glyph: FamilyGlyph, side: int) -> Image.Image:
    """An L mask `side` px square with the glyph's ink centred, its long side INK_SHARE of it."""
    probe = _font(glyph.font, 4 * side)
    x0, y0, x1, y1 = probe.getbbox(glyph.char)
    long = max(x1 - x0, y1 - y0)
    mask = Image.new("L", (side, side), 0)
    if long <= 0:
        return mask
    font = _font(glyph.font, max(4, round(4 * side * INK_SHARE * side / long)))
    x0, y0, x1, y1 = font.getbbox(glyph.char)
    at = ((side - (x1 - x0)) / 2 - x0, (side - (y1 - y0)) / 2 - y0)
    ImageDraw.Draw(mask).text(at, glyph.char, font=font, fill=255)
    return mask


class FamilyPainter(Painter):
    """The phone's painter, but an IconOp's name is a key of `glyphs` and drawn from that font."""

    def __init__(self, glyphs: dict[str, FamilyGlyph], seed: int = 0):
        super().__init__(seed)
        self.glyphs = glyphs

    def _icon(self, frame, op, clip) -> None:
        x0, y0, x1, y1 = (round(v) for v in (op.box.x0, op.box.y0, op.box.x1, op.box.y1))
        s = max(4, min(x1 - x0, y1 - y0))
        key = ("family", op.name, s)
        mask = self.masks.get(key)
        if mask is None:
            mask = self.masks.put(key, glyph_mask(self.glyphs[op.name], s), s * s)
        self._paste(frame, op.color, (x0, y0), mask, clip, (s, s))


def family_samples(glyphs: list[FamilyGlyph], per_glyph: int, seed: int, side: int, themes) -> np.ndarray:
    """(len(glyphs) * per_glyph, side, side) uint8 crops, glyph by glyph, drawn on `themes`' colours."""
    keys = {f"{g.family}:{g.name}": g for g in glyphs}
    painter = FamilyPainter(keys, seed)
    rng = random.Random(f"periguru-icons-family:{seed}")
    crops = np.zeros((len(glyphs) * per_glyph, side, side), np.uint8)
    for i, key in enumerate(k for k in keys for _ in range(per_glyph)):
        crops[i] = np.round(glyph_crop(rng, painter, key, themes, side) * 255)
    return crops
