"""What the learned models here train on: the simulated phone's themes that no benchmark holds out,
its two screen sizes, and procedurally generated screens."""

from __future__ import annotations

import random

from ..evaluation.held_out import HELD_OUT_THEMES

SIZES = ((1080, 2340), (720, 1600))


def training_themes() -> list[str]:
    from ..sim.render.themes import theme_names

    return [t for t in theme_names() if t not in HELD_OUT_THEMES]


def generated_phone(rng: random.Random, theme: str, size, app_id: str, file: str):
    """A phone showing a new generated screen (dark content for a dark theme)."""
    from ..sim.generated.screens import generate_screen
    from ..sim.runtime.phone import Phone
    from ..sim.spec.loader import build_app

    raw, _ = generate_screen(rng, app_id, dark="dark" in theme.split("-"))
    return Phone(build_app(raw, file), theme=theme, size=size, seed=rng.randrange(1000))
