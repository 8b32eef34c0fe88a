"""Real fonts (Roboto, DejaVu) at pixel sizes, cached, with cached text measurement.

A character the theme's font has no glyph for (★, ✓, → in Roboto) is drawn and measured with DejaVu
Sans instead: `runs()` splits a text into pieces that each font covers."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from PIL import ImageFont

from ...errors import PeriguruError
from .font_cmap import covered
from .icons import icon_font_path

ROBOTO = "/usr/share/fonts/truetype/roboto/unhinted/RobotoTTF"
DEJAVU = "/usr/share/fonts/truetype/dejavu"
FAMILIES = {
    "roboto": {
        "regular": f"{ROBOTO}/Roboto-Regular.ttf",
        "medium": f"{ROBOTO}/Roboto-Medium.ttf",
        "bold": f"{ROBOTO}/Roboto-Bold.ttf",
    },
    "roboto-condensed": {
        "regular": "/usr/share/fonts/truetype/roboto/unhinted/RobotoCondensed-Regular.ttf",
        "medium": "/usr/share/fonts/truetype/roboto/unhinted/RobotoCondensed-Medium.ttf",
        "bold": "/usr/share/fonts/truetype/roboto/unhinted/RobotoCondensed-Bold.ttf",
    },
    "dejavu": {
        "regular": f"{DEJAVU}/DejaVuSans.ttf",
        "medium": f"{DEJAVU}/DejaVuSans-Bold.ttf",
        "bold": f"{DEJAVU}/DejaVuSans-Bold.ttf",
    },
    "dejavu-serif": {
        "regular": f"{DEJAVU}/DejaVuSerif.ttf",
        "medium": f"{DEJAVU}/DejaVuSerif-Bold.ttf",
        "bold": f"{DEJAVU}/DejaVuSerif-Bold.ttf",
    },
}
FALLBACK = f"{DEJAVU}/DejaVuSans.ttf"
FALLBACK_FAMILY = "dejavu"


def _path(family: str, weight: str) -> str:
    path = FAMILIES.get(family, FAMILIES["roboto"]).get(weight) or FAMILIES["roboto"]["regular"]
    if Path(path).exists():
        return path
    if Path(FALLBACK).exists():
        return FALLBACK
    raise PeriguruError(f"font {path} is missing: install the Debian packages fonts-roboto and fonts-dejavu-core")


@lru_cache(maxsize=256)
def font(family: str, weight: str, size_px: int) -> ImageFont.FreeTypeFont:
    return ImageFont.truetype(_path(family, weight), max(4, int(size_px)))


def fallback_weight(weight: str) -> str:
    return "bold" if weight == "bold" else "regular"


@lru_cache(maxsize=4096)
def runs(family: str, weight: str, text: str) -> tuple[tuple[bool, str], ...]:
    """The text as (uses the fallback font, piece) runs; one (False, text) run when the font has every
    glyph (or when the fallback has none of the missing ones)."""
    own = covered(_path(family, weight))
    if not own or all(ord(ch) in own or ch in " \n\t" for ch in text):
        return ((False, text),)
    other = covered(_path(FALLBACK_FAMILY, fallback_weight(weight)))
    out: list[tuple[bool, str]] = []
    for ch in text:
        code = ord(ch)
        fallback = code not in own and code in other
        if out and out[-1][0] == fallback:
            out[-1] = (fallback, out[-1][1] + ch)
        else:
            out.append((fallback, ch))
    return tuple(out)


def run_font(family: str, weight: str, size_px: int, fallback: bool) -> ImageFont.FreeTypeFont:
    return font(FALLBACK_FAMILY, fallback_weight(weight), size_px) if fallback else font(family, weight, size_px)


@lru_cache(maxsize=64)
def icon_font(size_px: int) -> ImageFont.FreeTypeFont:
    return ImageFont.truetype(icon_font_path(), max(4, int(size_px)))


@lru_cache(maxsize=65536)
def text_width(family: str, weight: str, size_px: int, text: str) -> float:
    pieces = runs(family, weight, text)
    if len(pieces) == 1 and not pieces[0][0]:
        return font(family, weight, size_px).getlength(text)
    return sum(run_font(family, weight, size_px, fallback).getlength(piece) for fallback, piece in pieces)


MAX_LINE_CHARS = 512  # no line of any screen holds more characters; longer runs are cut before measuring


def largest_fitting(n: int, fits) -> int:
    """The largest k in 1..n with fits(k), for a fits() that holds up to some k (a binary search:
    log n measurements, never one a character); 1 when nothing fits."""
    lo, hi = 1, max(1, n)
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if fits(mid):
            lo = mid
        else:
            hi = mid - 1
    return lo


def wrap(family: str, weight: str, size_px: int, text: str, width: float, max_lines: int = 0) -> list[str]:
    """Break text into lines no wider than `width`; with `max_lines`, end the last with '…'."""

    def fits(piece: str) -> bool:
        return text_width(family, weight, size_px, piece) <= width

    lines: list[str] = []
    for paragraph in str(text).split("\n"):
        words, current = paragraph.split(" "), ""
        for word in words:
            if max_lines and len(lines) > max_lines:
                break  # the rest is cut anyway
            candidate = word if not current else current + " " + word
            if (len(candidate) <= MAX_LINE_CHARS and fits(candidate)) or not current:
                current = candidate
            else:
                lines.append(current)
                current = word
            while len(current) > 1 and (len(current) > MAX_LINE_CHARS or not fits(current)):
                window = current[:MAX_LINE_CHARS]
                cut = largest_fitting(len(window), lambda k, window=window: fits(window[:k]))
                lines.append(current[:cut])
                current = current[cut:]
                if max_lines and len(lines) > max_lines:
                    break
        lines.append(current)
        if max_lines and len(lines) > max_lines:
            break
    if max_lines and len(lines) > max_lines:
        lines = lines[:max_lines]
        lines[-1] = ellipsize(family, weight, size_px, lines[-1] + " …", width, force=True)
    return lines


def ellipsize(family: str, weight: str, size_px: int, text: str, width: float, force: bool = False) -> str:
    if not force and len(text) <= MAX_LINE_CHARS and text_width(family, weight, size_px, text) <= width:
        return text
    base = (text[:-2] if force else text)[:MAX_LINE_CHARS]

    def fits(k: int) -> bool:
        return text_width(family, weight, size_px, base[:k].rstrip() + "…") <= width

    if not base or not fits(1):
        return "…"
    return base[: largest_fitting(len(base), fits)].rstrip() + "…"
