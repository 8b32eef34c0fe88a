"""Every installed font family worth drawing a generated training screen with, by script.

Only files that exist are offered: with Debian's Roboto and DejaVu alone the catalog has a few Latin
families; `fonts-noto-core fonts-noto-cjk fonts-liberation2 fonts-lato fonts-open-sans
fonts-cantarell fonts-freefont-ttf fonts-droid-fallback` add many more and the CJK, Arabic, Hebrew,
Devanagari, Thai and other scripts. `face()` returns a regular or bold face of a family."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from PIL import ImageFont

TT = "/usr/share/fonts/truetype"
OT = "/usr/share/fonts/opentype"


@dataclass(frozen=True)
class Family:
    name: str
    script: str  # latin (Latin, Greek and Cyrillic where the font has them), cjk, arabic, ...
    regular: str
    bold: str
    index: int = 0  # the face inside a .ttc collection


_CANDIDATES = (
    Family(
        "roboto",
        "latin",
        f"{TT}/roboto/unhinted/RobotoTTF/Roboto-Regular.ttf",
        f"{TT}/roboto/unhinted/RobotoTTF/Roboto-Bold.ttf",
    ),
    Family(
        "roboto-condensed",
        "latin",
        f"{TT}/roboto/unhinted/RobotoCondensed-Regular.ttf",
        f"{TT}/roboto/unhinted/RobotoCondensed-Bold.ttf",
    ),
    Family("dejavu", "latin", f"{TT}/dejavu/DejaVuSans.ttf", f"{TT}/dejavu/DejaVuSans-Bold.ttf"),
    Family("dejavu-serif", "latin", f"{TT}/dejavu/DejaVuSerif.ttf", f"{TT}/dejavu/DejaVuSerif-Bold.ttf"),
    Family(
        "liberation-sans",
        "latin",
        f"{TT}/liberation2/LiberationSans-Regular.ttf",
        f"{TT}/liberation2/LiberationSans-Bold.ttf",
    ),
    Family(
        "liberation-serif",
        "latin",
        f"{TT}/liberation2/LiberationSerif-Regular.ttf",
        f"{TT}/liberation2/LiberationSerif-Bold.ttf",
    ),
    Family("lato", "latin", f"{TT}/lato/Lato-Regular.ttf", f"{TT}/lato/Lato-Bold.ttf"),
    Family("lato-light", "latin", f"{TT}/lato/Lato-Light.ttf", f"{TT}/lato/Lato-Black.ttf"),
    Family("open-sans", "latin", f"{TT}/open-sans/OpenSans-Regular.ttf", f"{TT}/open-sans/OpenSans-Bold.ttf"),
    Family("open-sans-light", "latin", f"{TT}/open-sans/OpenSans-Light.ttf", f"{TT}/open-sans/OpenSans-Semibold.ttf"),
    Family("cantarell", "latin", f"{OT}/cantarell/Cantarell-Regular.otf", f"{OT}/cantarell/Cantarell-Bold.otf"),
    Family("free-sans", "latin", f"{TT}/freefont/FreeSans.ttf", f"{TT}/freefont/FreeSansBold.ttf"),
    Family("free-serif", "latin", f"{TT}/freefont/FreeSerif.ttf", f"{TT}/freefont/FreeSerifBold.ttf"),
    Family("noto-sans", "latin", f"{TT}/noto/NotoSans-Regular.ttf", f"{TT}/noto/NotoSans-Bold.ttf"),
    Family("noto-serif", "latin", f"{TT}/noto/NotoSerif-Regular.ttf", f"{TT}/noto/NotoSerif-Bold.ttf"),
    Family(
        "noto-sans-display", "latin", f"{TT}/noto/NotoSansDisplay-Regular.ttf", f"{TT}/noto/NotoSansDisplay-Bold.ttf"
    ),
    Family("noto-sans-cjk", "cjk", f"{OT}/noto/NotoSansCJK-Regular.ttc", f"{OT}/noto/NotoSansCJK-Bold.ttc"),
    Family("noto-serif-cjk", "cjk", f"{OT}/noto/NotoSerifCJK-Regular.ttc", f"{OT}/noto/NotoSerifCJK-Bold.ttc"),
    Family("droid-fallback", "cjk", f"{TT}/droid/DroidSansFallbackFull.ttf", f"{TT}/droid/DroidSansFallbackFull.ttf"),
    Family("noto-sans-arabic", "arabic", f"{TT}/noto/NotoSansArabic-Regular.ttf", f"{TT}/noto/NotoSansArabic-Bold.ttf"),
    Family("noto-sans-hebrew", "hebrew", f"{TT}/noto/NotoSansHebrew-Regular.ttf", f"{TT}/noto/NotoSansHebrew-Bold.ttf"),
    Family(
        "noto-sans-devanagari",
        "devanagari",
        f"{TT}/noto/NotoSansDevanagari-Regular.ttf",
        f"{TT}/noto/NotoSansDevanagari-Bold.ttf",
    ),
    Family("noto-sans-thai", "thai", f"{TT}/noto/NotoSansThai-Regular.ttf", f"{TT}/noto/NotoSansThai-Bold.ttf"),
    Family(
        "noto-sans-bengali", "bengali", f"{TT}/noto/NotoSansBengali-Regular.ttf", f"{TT}/noto/NotoSansBengali-Bold.ttf"
    ),
    Family("noto-sans-tamil", "tamil", f"{TT}/noto/NotoSansTamil-Regular.ttf", f"{TT}/noto/NotoSansTamil-Bold.ttf"),
    Family(
        "noto-sans-georgian",
        "georgian",
        f"{TT}/noto/NotoSansGeorgian-Regular.ttf",
        f"{TT}/noto/NotoSansGeorgian-Bold.ttf",
    ),
)
CYRILLIC_GREEK = {
    "dejavu",
    "dejavu-serif",
    "liberation-sans",
    "liberation-serif",
    "open-sans",
    "noto-sans",
    "noto-serif",
}


@lru_cache(maxsize=1)
def installed() -> tuple[Family, ...]:
    return tuple(f for f in _CANDIDATES if Path(f.regular).exists() and Path(f.bold).exists())


def families(script: str) -> list[Family]:
    """The installed families that write `script` ("cyrillic" and "greek": the Latin ones that have them)."""
    if script in ("cyrillic", "greek"):
        return [f for f in installed() if f.name in CYRILLIC_GREEK]
    return [f for f in installed() if f.script == script]


def scripts() -> list[str]:
    """Scripts with at least one installed family (always "latin" where Roboto or DejaVu is)."""
    found = {f.script for f in installed()}
    if families("cyrillic"):
        found |= {"cyrillic", "greek"}
    return sorted(found)


@lru_cache(maxsize=512)
def face(family: Family, bold: bool, size_px: int) -> ImageFont.FreeTypeFont:
    path = family.bold if bold else family.regular
    return ImageFont.truetype(path, max(6, int(size_px)), index=family.index)
