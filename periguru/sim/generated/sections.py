"""The sections a generated screen's body is made of, by name (see screens.RECIPES)."""

from __future__ import annotations

from .control_sections import (
    carousel_section,
    chips_section,
    decor_section,
    form_section,
    media_section,
    profile_section,
    settings_section,
)
from .list_sections import grid_section, list_section

SECTIONS = {
    "list": list_section,
    "long_list": lambda b: list_section(b, long=True),
    "grid": grid_section,
    "settings": settings_section,
    "form": form_section,
    "media": media_section,
    "profile": profile_section,
    "chips": chips_section,
    "decor": decor_section,
    "carousel": carousel_section,
}
