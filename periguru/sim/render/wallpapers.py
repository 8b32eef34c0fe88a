"""Procedural wallpapers and photo-like backgrounds for generated training screens: gradients (linear,
radial, four-corner), soft colour blobs, fractal noise, bokeh, a starry night and the generated
landscape photos; nothing is read from disk. Drawn small and scaled up, as real wallpapers are soft."""

from __future__ import annotations

import colorsys

import cv2
import numpy as np

from . import images

KINDS = ("linear", "radial", "corners", "blobs", "noise", "bokeh", "night", "photo", "waves")
SMALL = 96  # the long side the wallpaper is drawn at before it is scaled up


def _colour(rng: np.random.Generator, dark: bool) -> np.ndarray:
    h, s = rng.random(), 0.35 + 0.6 * rng.random()
    v = 0.15 + 0.35 * rng.random() if dark else 0.55 + 0.45 * rng.random()
    return np.array(colorsys.hsv_to_rgb(h, s, v), np.float32) * 255


def _grid(w: int, h: int):
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    return xs / max(w - 1, 1), ys / max(h - 1, 1)


def _linear(w, h, rng, dark):
    xs, ys = _grid(w, h)
    angle = rng.uniform(0, 2 * np.pi)
    t = xs * np.cos(angle) + ys * np.sin(angle)
    t = (t - t.min()) / max(float(np.ptp(t)), 1e-6)
    a, b = _colour(rng, dark), _colour(rng, dark)
    return a * (1 - t[..., None]) + b * t[..., None]


def _radial(w, h, rng, dark):
    xs, ys = _grid(w, h)
    cx, cy = rng.uniform(0, 1, 2)
    t = np.clip(np.hypot(xs - cx, (ys - cy) * h / w) / rng.uniform(0.6, 1.6), 0, 1)
    a, b = _colour(rng, dark), _colour(rng, dark)
    return a * (1 - t[..., None]) + b * t[..., None]


def _corners(w, h, rng, dark):
    xs, ys = _grid(w, h)
    c = [_colour(rng, dark) for _ in range(4)]
    top = c[0] * (1 - xs[..., None]) + c[1] * xs[..., None]
    bottom = c[3] * (1 - xs[..., None]) + c[2] * xs[..., None]
    return top * (1 - ys[..., None]) + bottom * ys[..., None]


def _blobs(w, h, rng, dark):
    out = _linear(w, h, rng, dark)
    xs, ys = _grid(w, h)
    for _ in range(int(rng.integers(3, 8))):
        cx, cy, r = rng.uniform(-0.1, 1.1), rng.uniform(-0.1, 1.1), rng.uniform(0.15, 0.5)
        weight = np.exp(-(((xs - cx) ** 2 + ((ys - cy) * h / w) ** 2) / (r * r)))[..., None]
        out = out * (1 - weight) + _colour(rng, dark) * weight
    return out


def _noise(w, h, rng, dark):
    """Fractal value noise tinted between two colours (rock, clouds, fabric)."""
    field = np.zeros((h, w), np.float32)
    for octave in range(5):
        cells = 2 ** (octave + 1)
        coarse = rng.random((cells + 1, cells + 1)).astype(np.float32)
        field += cv2.resize(coarse, (w, h), interpolation=cv2.INTER_CUBIC) / (1.6**octave)
    field = (field - field.min()) / max(float(np.ptp(field)), 1e-6)
    a, b = _colour(rng, dark), _colour(rng, dark)
    return a * (1 - field[..., None]) + b * field[..., None]


def _bokeh(w, h, rng, dark):
    out = _linear(w, h, rng, True) * (0.6 if dark else 1.0)
    canvas = out.copy()
    for _ in range(int(rng.integers(8, 25))):
        cx, cy = int(rng.uniform(0, w)), int(rng.uniform(0, h))
        r = max(2, int(rng.uniform(0.03, 0.12) * w))
        cv2.circle(canvas, (cx, cy), r, _colour(rng, False).tolist(), -1, cv2.LINE_AA)
    return out * 0.45 + cv2.GaussianBlur(canvas, (0, 0), 1.2) * 0.55


def _night(w, h, rng, dark):
    """A dark sky full of small bright specks: texture that must not be read as icons."""
    out = _linear(w, h, rng, True) * 0.5
    count = int(w * h * rng.uniform(0.005, 0.03))
    ys, xs = rng.integers(0, h, count), rng.integers(0, w, count)
    out[ys, xs] = rng.uniform(150, 255, (count, 1))
    return out


def _waves(w, h, rng, dark):
    xs, ys = _grid(w, h)
    k, phase = rng.uniform(3, 12), rng.uniform(0, 6.3)
    t = 0.5 + 0.5 * np.sin(k * (ys + 0.25 * np.sin(rng.uniform(2, 6) * xs + phase)))
    a, b = _colour(rng, dark), _colour(rng, dark)
    return a * (1 - t[..., None]) + b * t[..., None]


def _photo(w, h, rng, dark):
    picture = images.generate(f"photo:wallpaper-{int(rng.integers(1 << 30))}", w, h, int(rng.integers(1000)))
    out = np.asarray(picture, np.float32)
    return out * 0.6 if dark else out


_MAKERS = {
    "linear": _linear,
    "radial": _radial,
    "corners": _corners,
    "blobs": _blobs,
    "noise": _noise,
    "bokeh": _bokeh,
    "night": _night,
    "photo": _photo,
    "waves": _waves,
}


def wallpaper(
    rng: np.random.Generator, width: int, height: int, dark: bool = False, kind: str | None = None
) -> np.ndarray:
    """A (height, width, 3) uint8 background of `kind` (one of KINDS; random when None)."""
    kind = kind or KINDS[int(rng.integers(len(KINDS)))]
    scale = SMALL / max(width, height)
    w, h = max(8, round(width * scale)), max(8, round(height * scale))
    small = np.clip(_MAKERS[kind](w, h, rng, dark), 0, 255).astype(np.uint8)
    if kind == "night":  # specks stay sharp: drawn at a quarter of the screen, scaled without smoothing
        w4, h4 = max(8, width // 4), max(8, height // 4)
        small = np.clip(_night(w4, h4, rng, dark), 0, 255).astype(np.uint8)
        return cv2.resize(small, (width, height), interpolation=cv2.INTER_NEAREST)
    return cv2.resize(small, (width, height), interpolation=cv2.INTER_CUBIC)
