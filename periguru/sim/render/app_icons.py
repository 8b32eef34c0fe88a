"""Launcher app icons for generated training screens: a rounded square, a squircle, a circle or a
full square, filled flat or with a gradient (or a generated picture), bearing a glyph, a letter or a
two-tone mark, as real home screens show them. Returns RGBA, so that the wallpaper shows round it."""

from __future__ import annotations

import colorsys

import numpy as np
from PIL import Image, ImageDraw

from . import fonts, images
from .icons import icon_codepoints

SHAPES = ("rounded", "squircle", "circle", "square")
SUPERSAMPLE = 2


def _hsv(h: float, s: float, v: float) -> tuple[int, int, int]:
    r, g, b = colorsys.hsv_to_rgb(h % 1.0, min(max(s, 0.0), 1.0), min(max(v, 0.0), 1.0))
    return int(r * 255), int(g * 255), int(b * 255)


def _mask(size: int, shape: str) -> Image.Image:
    s = size * SUPERSAMPLE
    big = Image.new("L", (s, s), 0)
    d = ImageDraw.Draw(big)
    if shape == "circle":
        d.ellipse((0, 0, s - 1, s - 1), fill=255)
    else:
        radius = {"rounded": 0.22, "squircle": 0.34, "square": 0.06}[shape] * s
        d.rounded_rectangle((0, 0, s - 1, s - 1), radius=radius, fill=255)
    return big.resize((size, size), Image.BOX)


def _fill(size: int, rng: np.random.Generator) -> Image.Image:
    hue = rng.random()
    style = rng.random()
    if style < 0.15:
        return images.generate(f"art:icon-{int(rng.integers(1 << 30))}", size, size, int(rng.integers(1000)))
    top = _hsv(hue, 0.5 + 0.5 * rng.random(), 0.75 + 0.25 * rng.random())
    if style < 0.55:
        return Image.new("RGB", (size, size), top if rng.random() < 0.85 else (250, 250, 250))
    bottom = _hsv(hue + rng.uniform(-0.15, 0.15), 0.6 + 0.4 * rng.random(), 0.5 + 0.4 * rng.random())
    t = np.linspace(0, 1, size, dtype=np.float32)[:, None, None]
    arr = np.array(top, np.float32) * (1 - t) + np.array(bottom, np.float32) * t
    return Image.fromarray(np.broadcast_to(arr, (size, size, 3)).astype(np.uint8), "RGB")


def _mark(icon: Image.Image, rng: np.random.Generator) -> None:
    size = icon.size[0]
    d = ImageDraw.Draw(icon)
    background = icon.getpixel((size // 2, size // 8))
    light = sum(background[:3]) > 600
    ink = _hsv(rng.random(), 0.8, 0.8) if light else (255, 255, 255)
    kind = rng.random()
    if kind < 0.55:
        names = list(icon_codepoints())
        glyph = names[int(rng.integers(len(names)))]
        d.text(
            (size / 2, size / 2),
            icon_codepoints()[glyph],
            font=fonts.icon_font(int(size * rng.uniform(0.5, 0.7))),
            fill=ink,
            anchor="mm",
        )
    elif kind < 0.85:
        letter = chr(int(rng.integers(ord("A"), ord("Z") + 1)))
        face = fonts.font("roboto", "bold", int(size * rng.uniform(0.45, 0.65)))
        d.text((size / 2, size / 2), letter, font=face, fill=ink, anchor="mm")
    else:  # a two-tone geometric mark
        r = size * rng.uniform(0.18, 0.3)
        c = size / 2
        d.ellipse((c - r, c - r, c + r, c + r), fill=ink)
        d.rectangle((c - r * 0.3, c - r * 1.3, c + r * 0.3, c + r * 0.2), fill=_hsv(rng.random(), 0.7, 0.95))


def app_icon(rng: np.random.Generator, size: int, shape: str | None = None) -> Image.Image:
    """An RGBA app icon `size` pixels square, of `shape` (one of SHAPES; random when None)."""
    size = max(8, int(size))
    shape = shape or SHAPES[int(rng.integers(len(SHAPES)))]
    icon = _fill(size, rng).convert("RGB")
    _mark(icon, rng)
    out = icon.convert("RGBA")
    out.putalpha(_mask(size, shape))
    return out
