"""Glyphs of other icon families for training and tuning: those that mean one of the labeller's
glyphs learn that glyph, the others learn "not an icon" (the reject class), so that a glyph of a
family it never saw is more often left unlabelled than named wrong."""

from __future__ import annotations

import numpy as np

from .families import REJECT_FAMILIES, TUNING_FAMILY, family_glyphs
from .family_crops import family_samples
from .glyphs import training_theme_styles
from .meanings import accepted, meaning


def reject_crops(classes, per_glyph: int, seed: int, side: int, families=REJECT_FAMILIES):
    """(crops (n, side, side) uint8, class indices (n,)) of every glyph of `families` that means a
    glyph of `classes` or none of them, drawn on training themes."""
    index, background = classes.index, classes.background
    glyphs, targets = [], []
    for family in families:
        for glyph in family_glyphs(family):
            meant = meaning(glyph)
            if meant is None or (meant and meant not in index):
                continue
            glyphs.append(glyph)
            targets.append(index[meant] if meant else background)
    crops = family_samples(glyphs, per_glyph, seed, side, training_theme_styles())
    return crops, np.repeat(np.asarray(targets, np.int64), per_glyph)


def tuning_crops(per_glyph: int, seed: int, side: int, family: str = TUNING_FAMILY):
    """(crops, each crop's right labels) of the tuning family, drawn on training themes."""
    glyphs = list(family_glyphs(family))
    crops = family_samples(glyphs, per_glyph, seed + 1, side, training_theme_styles())
    return crops, [accepted(g) for g in glyphs for _ in range(per_glyph)]
