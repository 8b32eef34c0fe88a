"""The glyphs the labeller learns: every icon name the ten apps and the generated screens use, and
the phone's own choices (the toolbar's back and drawer buttons, a search field's magnifier)."""

from __future__ import annotations

import random
import re
from dataclasses import dataclass
from functools import cached_property

import yaml

from ...sim.spec.apps import BUILTIN_DIR

APP_FILES = BUILTIN_DIR
LAYOUT_ICONS = ("arrow_back", "menu", "search")
GENERATED_SCREENS = 400  # generator seeds walked; its last new name shows up near seed 120
NOT_AN_ICON = ""  # the extra class of boxes a detector calls icons that show no known glyph
_QUOTED = re.compile(r"'([a-z0-9_]+)'|\"([a-z0-9_]+)\"")


@dataclass(frozen=True)
class GlyphClasses:
    names: tuple[str, ...]  # the glyphs learnt, in output order; NOT_AN_ICON is the class after them
    aliases: dict[str, str]  # a name drawn exactly like a learnt one -> that one

    @property
    def labels(self) -> list[str]:
        return [*self.names, NOT_AN_ICON]

    @property
    def background(self) -> int:
        return len(self.names)

    @cached_property
    def index(self) -> dict[str, int]:
        """The class of every glyph name, aliases included."""
        index = {name: k for k, name in enumerate(self.names)}
        return {**index, **{alias: index[name] for alias, name in self.aliases.items()}}


def icon_classes() -> GlyphClasses:
    used = used_icon_names()
    aliases = drawn_alike(used)
    return GlyphClasses(tuple(n for n in used if n not in aliases), aliases)


def drawn_alike(names: list[str], size: int = 48) -> dict[str, str]:
    """Names whose glyph looks exactly like an earlier name's (Material Icons has a few: camera_alt and
    photo_camera, email and mail), each mapped to that earlier name."""
    import numpy as np
    from PIL import Image, ImageDraw

    from ...sim.render import fonts
    from ...sim.render.icons import icon_char

    drawings, aliases = {}, {}
    for name in names:
        mask = Image.new("L", (size, size), 0)
        ImageDraw.Draw(mask).text(
            (size / 2, size / 2), icon_char(name), font=fonts.icon_font(size), fill=255, anchor="mm"
        )
        drawing = np.asarray(mask, np.float32) / 255
        twin = next((other for other, seen in drawings.items() if np.abs(seen - drawing).mean() < 0.01), None)
        if twin is None:
            drawings[name] = drawing
        else:
            aliases[name] = twin
    return aliases


def used_icon_names() -> list[str]:
    """Sorted glyph names (Material Icons)."""
    from ...sim.generated.screens import generate_screen

    names = set(LAYOUT_ICONS)
    for path in sorted(APP_FILES.glob("*.yaml")):
        names |= icon_names_in(yaml.safe_load(path.read_text(encoding="utf-8")))
    for seed in range(GENERATED_SCREENS):
        raw, _ = generate_screen(random.Random(seed), f"icons{seed}", dark=seed % 2 == 1)
        names |= icon_names_in(raw)
    return sorted(names)


def icon_names_in(spec) -> set[str]:
    """The value of every `icon:` key; of a template, the quoted names it chooses between. A template
    that only points into data (`{item.icon}`) adds nothing: the data's own `icon:` keys count."""
    from ...sim.render.icons import is_icon

    found: set[str] = set()
    if isinstance(spec, dict):
        for key, value in spec.items():
            if key == "icon" and isinstance(value, str):
                candidates = [a or b for a, b in _QUOTED.findall(value)] if "{" in value else [value]
                found |= {name for name in candidates if is_icon(name)}
            else:
                found |= icon_names_in(value)
    elif isinstance(spec, list):
        for value in spec:
            found |= icon_names_in(value)
    return found
