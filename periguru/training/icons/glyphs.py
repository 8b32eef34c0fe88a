"""Glyphs drawn by the phone's own painter on their own: each icon name on theme colours (and some
random ones), at many sizes, sometimes on a filled container (a FAB, a selected tab's pill) or under
a badge, then cut out by a detector-like box."""

from __future__ import annotations

import random

import numpy as np

from ...geometry import Box
from ...perception.icons.preprocess import icon_input
from ..screens import training_themes
from .boxes import detector_like, ink_box

GROUNDS = ("background", "surface", "surface_variant", "status_bar", "nav_bar")
INKS = ("on_surface", "muted", "primary")
MIN_DISTANCE = 60.0  # colour distance between a glyph and what it is drawn on


def training_theme_styles() -> list:
    from ...sim.render.themes import parse_theme

    return [parse_theme(t) for t in training_themes()]


def _colours(rng: random.Random, themes) -> tuple[tuple, tuple]:
    """(what the glyph is drawn on, the glyph's colour), far enough apart to be seen."""
    for _ in range(20):
        theme = rng.choice(themes)
        pick = rng.random()
        if pick < 0.6:
            ground, ink = getattr(theme, rng.choice(GROUNDS)), getattr(theme, rng.choice(INKS))
        elif pick < 0.75:
            ground, ink = theme.primary_container, theme.on_primary_container
        elif pick < 0.85:
            ground, ink = theme.primary, theme.on_primary
        else:
            ground, ink = tuple(rng.randrange(256) for _ in range(3)), tuple(rng.randrange(256) for _ in range(3))
        if np.linalg.norm(np.subtract(ground, ink)) >= MIN_DISTANCE:
            return ground, ink
    return (255, 255, 255), (28, 27, 31)


def glyph_crop(rng: random.Random, painter, name: str, themes, side: int) -> np.ndarray:
    from ...sim.render.canvas import IconOp, Rect

    s = rng.randint(18, 100)  # glyph side in pixels: 16-36 dp on 720 to 1080 wide screens
    room = 3 * s
    glyph = Box(s, s, 2 * s, 2 * s)
    ground, ink = _colours(rng, themes)
    ops, box = [Rect(Box(0, 0, room, room), ground)], None
    if rng.random() < 0.12:  # a filled container, cut out whole (a FAB) or around the glyph (a tab pill)
        container, _ = _colours(rng, themes)
        half = s * rng.uniform(0.7, 1.2)
        shape = Box(1.5 * s - half, 1.5 * s - half, 1.5 * s + half, 1.5 * s + half)
        ops.append(Rect(shape, container, radius=half * rng.uniform(0.3, 1.0)))
        box = shape if rng.random() < 0.5 else None
        if np.linalg.norm(np.subtract(container, ink)) < MIN_DISTANCE:
            ink = tuple(255 - c for c in container)
    ops.append(IconOp(glyph, name, ink))
    if rng.random() < 0.08:  # a count badge at the top right
        h = 0.6 * s
        ops.append(
            Rect(Box(1.75 * s, 0.85 * s, 1.75 * s + h * rng.uniform(1, 1.6), 0.85 * s + h), (179, 38, 30), radius=h / 2)
        )
    image = painter.paint(ops, room, room)
    if box is None:
        box = detector_like(rng, glyph, ink_box(image, glyph))
    return icon_input(image, box, side)


def glyph_samples(names: list[str], per_name: int, seed: int, side: int, themes=None):
    """(crops (n, side, side) uint8, class indices (n,)): `per_name` crops of every name, drawn on
    `themes`' colours (parsed themes; default: the training themes)."""
    from ...sim.render.painter import Painter

    rng, painter = random.Random(f"periguru-icons-glyphs:{seed}"), Painter(seed)
    themes = themes or training_theme_styles()
    crops = np.zeros((len(names) * per_name, side, side), np.uint8)
    classes = np.repeat(np.arange(len(names)), per_name)
    for i, k in enumerate(classes):
        crops[i] = np.round(glyph_crop(rng, painter, names[k], themes, side) * 255)
    return crops, classes
