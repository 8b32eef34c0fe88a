"""Icon glyphs live in square boxes with a margin (2 dp of 24 in Material icons)."""

from __future__ import annotations

from ..geometry import Box

ICON_PAD = 0.1


def icon_box(ink: Box, pad: float = ICON_PAD) -> Box:
    """Grow the short side of the ink's box to the long one, then each side by `pad` of it."""
    half = max(ink.width, ink.height) * (0.5 + pad)
    centre = ink.center
    return Box(centre.x - half, centre.y - half, centre.x + half, centre.y + half)
