"""Material Icons by name: the glyph font and its name -> code point map (Debian's package)."""

from __future__ import annotations

import difflib
import re
from functools import lru_cache
from pathlib import Path

from ...errors import PeriguruError

FONT_PATHS = (
    "/usr/share/fonts/truetype/material-design-icons-iconfont/MaterialIcons-Regular.ttf",
    "/usr/share/fonts-material-design-icons-iconfont/fonts/MaterialIcons-Regular.ttf",
)
NAME_MAPS = (
    "/usr/share/fonts-material-design-icons-iconfont/scss/_variables.scss",
    "/usr/share/fonts/truetype/material-design-icons-iconfont/codepoints",
)
INSTALL_HINT = "install the Debian package fonts-material-design-icons-iconfont"


@lru_cache(maxsize=1)
def icon_font_path() -> str:
    for path in FONT_PATHS:
        if Path(path).exists():
            return path
    raise PeriguruError(f"the Material Icons font is missing: {INSTALL_HINT}")


@lru_cache(maxsize=1)
def icon_codepoints() -> dict[str, str]:
    """Every icon name and its character."""
    for path in NAME_MAPS:
        if not Path(path).exists():
            continue
        text = Path(path).read_text(encoding="utf-8")
        pairs = re.findall(r'"([a-z0-9_]+)":\s*([0-9a-f]{4,5})', text) or re.findall(
            r"^([a-z0-9_]+) ([0-9a-f]{4,5})$", text, re.MULTILINE
        )
        if pairs:
            return {name: chr(int(code, 16)) for name, code in pairs}
    raise PeriguruError(f"the Material Icons name map is missing: {INSTALL_HINT}")


def is_icon(name: str) -> bool:
    return name in icon_codepoints()


def icon_char(name: str) -> str:
    try:
        return icon_codepoints()[name]
    except KeyError:
        close = difflib.get_close_matches(str(name), list(icon_codepoints()), n=4, cutoff=0.75)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise PeriguruError(
            f"unknown icon {name!r}{hint} (names: Material Icons, e.g. search, menu, arrow_back)"
        ) from None


def spoken_name(name: str) -> str:
    """What a screen reader would say for an icon without a description."""
    return name.replace("_", " ").strip()
