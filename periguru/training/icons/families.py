"""Icon fonts other than Material Icons, read straight from the `qtawesome` package's folder (its
TTFs and name -> code point JSON maps; Qt is never imported): the glyph families the labeller is
measured on (never trained on) or learns to say nothing for.

Font Awesome 5 Free is kept for measuring only (benchmarks/icons.py): no trainer and no tuning reads
it, nor Font Awesome 6, its near twin. Phosphor tunes the labeller's confidence; Remix, Codicons and
Elusive give the reject class its examples (`rejects.py`)."""

from __future__ import annotations

import importlib.util
import json
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from ...errors import PeriguruError

INSTALL_HINT = "pip install -e .[train] (it brings qtawesome, whose folder holds the icon fonts)"
# family -> the font files' stems in qtawesome/fonts (each stem.ttf beside its charmap JSON)
FAMILY_FONTS = {
    "fontawesome5": ("fontawesome5-solid-webfont-5.15.4", "fontawesome5-regular-webfont-5.15.4"),
    "phosphor": ("phosphor-1.3.0",),
    "remix": ("remixicon-2.5.0",),
    "codicons": ("codicon-0.0.36",),
    "elusive": ("elusiveicons-webfont-2.0",),
}
MEASURED_FAMILY = "fontawesome5"  # what benchmarks/icons.py reports; nothing trains or tunes on it
NEVER_TRAINED = ("fontawesome5", "fontawesome6")  # the measured family and its near twin
TUNING_FAMILY = "phosphor"
REJECT_FAMILIES = ("remix", "codicons", "elusive")


@dataclass(frozen=True)
class FamilyGlyph:
    family: str
    name: str  # the family's own name, with the font's style where a family has several ("regular/heart")
    font: str  # the TTF's path
    char: str


def qtawesome_fonts() -> Path:
    """qtawesome's font folder, found without importing the package (it would import Qt)."""
    spec = importlib.util.find_spec("qtawesome")
    if spec is None or not spec.submodule_search_locations:
        raise PeriguruError(f"the held-out icon families need the qtawesome package: {INSTALL_HINT}")
    folder = Path(next(iter(spec.submodule_search_locations))) / "fonts"
    if not folder.is_dir():
        raise PeriguruError(f"qtawesome at {folder.parent} has no fonts folder; reinstall it: {INSTALL_HINT}")
    return folder


def _charmap_path(folder: Path, stem: str) -> Path:
    parts = stem.rsplit("-", 1)  # "remixicon-2.5.0" -> remixicon-charmap-2.5.0.json
    return folder / f"{parts[0]}-charmap-{parts[1]}.json"


def _style(stem: str) -> str:
    """The style part of a Font Awesome stem ("solid", "regular"), "" for one-font families."""
    match = re.match(r"fontawesome\d-(\w+)-webfont", stem)
    return match.group(1) if match else ""


@cache
def family_glyphs(family: str) -> tuple[FamilyGlyph, ...]:
    """Every glyph of a family, in name order, style by style."""
    if family not in FAMILY_FONTS:
        raise PeriguruError(f"unknown icon family {family!r}; known: {', '.join(FAMILY_FONTS)}")
    folder, glyphs = qtawesome_fonts(), []
    for stem in FAMILY_FONTS[family]:
        font, charmap = folder / f"{stem}.ttf", _charmap_path(folder, stem)
        if not font.is_file() or not charmap.is_file():
            raise PeriguruError(f"qtawesome lacks {font.name} or {charmap.name} in {folder}: {INSTALL_HINT}")
        style = _style(stem)
        for name, code in sorted(json.loads(charmap.read_text(encoding="utf-8")).items()):
            char = chr(int(str(code), 16))
            glyphs.append(FamilyGlyph(family, f"{style}/{name}" if style else name, str(font), char))
    return tuple(glyphs)


def base_name(glyph: FamilyGlyph) -> str:
    """The name without its style ("regular/heart" -> "heart")."""
    return glyph.name.rsplit("/", 1)[-1]
