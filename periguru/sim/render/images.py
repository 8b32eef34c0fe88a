"""Generated pictures for apps: photos, avatars, products, food, art, patterns and logos.

`"kind:key"` and the phone's seed decide the picture; nothing is read from disk. Pictures are
drawn small and scaled up (they are soft anyway), so that a new one costs a few milliseconds.
"""

from __future__ import annotations

import colorsys
import hashlib

import numpy as np
from PIL import Image, ImageDraw, ImageFilter

from ...errors import PeriguruError

KINDS = ("photo", "avatar", "product", "food", "art", "pattern", "logo")
PRODUCT_SHAPES = ("mug", "bottle", "shoe", "shirt", "phone", "laptop", "bag", "watch", "book", "chair", "lamp", "box")
COLOR_WORDS = {
    "red": (200, 40, 45),
    "blue": (40, 90, 200),
    "green": (40, 150, 80),
    "yellow": (235, 195, 40),
    "black": (35, 35, 38),
    "white": (240, 240, 236),
    "grey": (140, 140, 145),
    "gray": (140, 140, 145),
    "orange": (240, 130, 30),
    "pink": (235, 120, 170),
    "purple": (120, 60, 170),
    "brown": (130, 85, 50),
    "navy": (25, 40, 95),
    "teal": (20, 140, 140),
    "beige": (220, 200, 165),
    "silver": (190, 192, 198),
    "gold": (212, 170, 60),
}
MAX_SIDE = 320


def _rng(kind: str, key: str, seed: int) -> np.random.Generator:
    digest = hashlib.blake2b(f"{kind}:{key}:{seed}".encode(), digest_size=8).digest()
    return np.random.default_rng(int.from_bytes(digest, "little"))


def _hsv(h: float, s: float, v: float) -> tuple[int, int, int]:
    r, g, b = colorsys.hsv_to_rgb(h % 1.0, min(max(s, 0), 1), min(max(v, 0), 1))
    return int(r * 255), int(g * 255), int(b * 255)


def _gradient(w: int, h: int, top, bottom, horizontal: bool = False) -> Image.Image:
    t = np.linspace(0.0, 1.0, w if horizontal else h, dtype=np.float32)
    a, b = np.array(top, np.float32), np.array(bottom, np.float32)
    line = (a[None, :] * (1 - t[:, None]) + b[None, :] * t[:, None]).astype(np.uint8)
    if horizontal:
        arr = np.broadcast_to(line[None, :, :], (h, w, 3))
    else:
        arr = np.broadcast_to(line[:, None, :], (h, w, 3))
    return Image.fromarray(np.ascontiguousarray(arr), "RGB")


def _word_color(key: str, rng) -> tuple[int, int, int]:
    for word in key.replace("_", "-").split("-"):
        if word in COLOR_WORDS:
            return COLOR_WORDS[word]
    return _hsv(rng.random(), 0.55 + 0.35 * rng.random(), 0.55 + 0.4 * rng.random())


def _photo(w, h, key, rng) -> Image.Image:
    scene = rng.integers(0, 4)
    hue = rng.random()
    if scene == 3:
        top, bottom = _hsv(0.62, 0.6, 0.25), _hsv(0.05, 0.5, 0.75)
    else:
        top, bottom = _hsv(0.55 + 0.08 * rng.random(), 0.5, 0.95), _hsv(0.1 + 0.05 * rng.random(), 0.25, 1.0)
    img = _gradient(w, h, top, bottom)
    d = ImageDraw.Draw(img)
    sx, sy, r = w * (0.2 + 0.6 * rng.random()), h * (0.15 + 0.2 * rng.random()), h * (0.06 + 0.05 * rng.random())
    d.ellipse((sx - r, sy - r, sx + r, sy + r), fill=_hsv(0.12, 0.5, 1.0) if scene != 3 else (250, 240, 220))
    if scene == 1:  # a city skyline
        x = 0.0
        while x < w:
            bw = w * (0.06 + 0.1 * rng.random())
            bh = h * (0.25 + 0.45 * rng.random())
            shade = _hsv(hue, 0.15, 0.25 + 0.3 * rng.random())
            d.rectangle((x, h - bh, x + bw, h), fill=shade)
            for wy in np.arange(h - bh + 4, h - 4, max(3, h * 0.05)):
                for wx in np.arange(x + 3, x + bw - 3, max(3, w * 0.03)):
                    if rng.random() < 0.45:
                        d.rectangle((wx, wy, wx + 1.5, wy + 1.5), fill=(250, 225, 140))
            x += bw + 1
    else:  # layers of hills or mountains, perhaps with water
        layers = 3
        for i in range(layers):
            base = h * (0.45 + 0.15 * i)
            xs = np.linspace(0, w, 9)
            ys = base - h * (0.25 - 0.06 * i) * rng.random(9)
            points = [(0, h)] + list(zip(xs.tolist(), ys.tolist())) + [(w, h)]
            green = _hsv(0.25 + 0.15 * rng.random() if scene != 2 else 0.6, 0.45, 0.55 - 0.13 * i)
            d.polygon(points, fill=green)
        if scene == 2:
            d.rectangle((0, h * 0.72, w, h), fill=_hsv(0.57, 0.55, 0.75))
            for i in range(6):
                y = h * (0.75 + 0.04 * i)
                d.line(
                    (w * rng.random() * 0.5, y, w * (0.5 + 0.5 * rng.random()), y), fill=_hsv(0.57, 0.3, 0.9), width=1
                )
    return img.filter(ImageFilter.GaussianBlur(0.6))


def _avatar(w, h, key, rng) -> Image.Image:
    bg = _hsv(rng.random(), 0.25 + 0.2 * rng.random(), 0.9)
    img = _gradient(w, h, bg, _hsv(rng.random(), 0.3, 0.75))
    d = ImageDraw.Draw(img)
    skin = [(255, 220, 190), (230, 185, 150), (190, 140, 100), (140, 95, 65), (100, 70, 50)][rng.integers(0, 5)]
    hair = [(40, 30, 25), (90, 60, 35), (200, 160, 90), (150, 60, 30), (30, 30, 30), (180, 180, 185)][
        rng.integers(0, 6)
    ]
    shirt = _hsv(rng.random(), 0.6, 0.7)
    cx = w / 2
    d.ellipse((cx - w * 0.42, h * 0.68, cx + w * 0.42, h * 1.35), fill=shirt)
    d.rectangle((cx - w * 0.09, h * 0.52, cx + w * 0.09, h * 0.72), fill=skin)
    head = (cx - w * 0.2, h * 0.2, cx + w * 0.2, h * 0.64)
    long_hair = rng.random() < 0.45
    if long_hair:
        d.rounded_rectangle((cx - w * 0.25, h * 0.16, cx + w * 0.25, h * 0.78), radius=w * 0.2, fill=hair)
    d.ellipse(head, fill=skin)
    d.chord((cx - w * 0.22, h * 0.14, cx + w * 0.22, h * 0.5), 180, 360, fill=hair)
    eye_y = h * 0.42
    for ex in (cx - w * 0.075, cx + w * 0.075):
        d.ellipse((ex - w * 0.018, eye_y - h * 0.018, ex + w * 0.018, eye_y + h * 0.018), fill=(40, 30, 30))
    d.arc((cx - w * 0.07, h * 0.46, cx + w * 0.07, h * 0.56), 20, 160, fill=(150, 60, 60), width=max(1, w // 60))
    return img


def _product(w, h, key, rng) -> Image.Image:
    words = key.replace("_", "-").split("-")
    shape = words[0] if words and words[0] in PRODUCT_SHAPES else PRODUCT_SHAPES[rng.integers(0, len(PRODUCT_SHAPES))]
    color = _word_color(key, rng)
    img = _gradient(w, h, _hsv(rng.random(), 0.06, 0.98), _hsv(rng.random(), 0.08, 0.88))
    d = ImageDraw.Draw(img)
    dark = tuple(int(c * 0.7) for c in color)
    light = tuple(min(255, int(c * 1.25 + 30)) for c in color)
    cx, cy, s = w / 2, h / 2, min(w, h)
    d.ellipse((cx - s * 0.32, cy + s * 0.3, cx + s * 0.32, cy + s * 0.38), fill=(205, 205, 205))
    if shape == "mug":
        d.rounded_rectangle((cx - s * 0.22, cy - s * 0.22, cx + s * 0.16, cy + s * 0.32), radius=s * 0.04, fill=color)
        d.ellipse(
            (cx + s * 0.08, cy - s * 0.12, cx + s * 0.32, cy + s * 0.18), outline=dark, width=max(2, int(s * 0.05))
        )
        d.ellipse((cx - s * 0.22, cy - s * 0.26, cx + s * 0.16, cy - s * 0.18), fill=dark)
    elif shape == "bottle":
        d.rounded_rectangle((cx - s * 0.12, cy - s * 0.1, cx + s * 0.12, cy + s * 0.34), radius=s * 0.06, fill=color)
        d.rectangle((cx - s * 0.05, cy - s * 0.3, cx + s * 0.05, cy - s * 0.08), fill=color)
        d.rectangle((cx - s * 0.06, cy - s * 0.36, cx + s * 0.06, cy - s * 0.28), fill=dark)
        d.rectangle((cx - s * 0.12, cy + s * 0.02, cx + s * 0.12, cy + s * 0.14), fill=light)
    elif shape == "shoe":
        d.polygon(
            [
                (cx - s * 0.36, cy + s * 0.22),
                (cx - s * 0.3, cy - s * 0.08),
                (cx - s * 0.1, cy - s * 0.1),
                (cx + s * 0.08, cy + s * 0.06),
                (cx + s * 0.36, cy + s * 0.12),
                (cx + s * 0.38, cy + s * 0.26),
            ],
            fill=color,
        )
        d.rectangle((cx - s * 0.37, cy + s * 0.22, cx + s * 0.38, cy + s * 0.28), fill=(245, 245, 245))
        for i in range(3):
            x = cx - s * (0.2 - 0.07 * i)
            d.line((x, cy - s * 0.02, x + s * 0.05, cy + s * 0.04), fill=light, width=max(1, int(s * 0.02)))
    elif shape == "shirt":
        d.polygon(
            [
                (cx - s * 0.14, cy - s * 0.3),
                (cx - s * 0.36, cy - s * 0.16),
                (cx - s * 0.28, cy - s * 0.02),
                (cx - s * 0.2, cy - s * 0.06),
                (cx - s * 0.2, cy + s * 0.34),
                (cx + s * 0.2, cy + s * 0.34),
                (cx + s * 0.2, cy - s * 0.06),
                (cx + s * 0.28, cy - s * 0.02),
                (cx + s * 0.36, cy - s * 0.16),
                (cx + s * 0.14, cy - s * 0.3),
            ],
            fill=color,
        )
        d.chord((cx - s * 0.1, cy - s * 0.38, cx + s * 0.1, cy - s * 0.22), 0, 180, fill=dark)
    elif shape == "phone":
        d.rounded_rectangle((cx - s * 0.17, cy - s * 0.34, cx + s * 0.17, cy + s * 0.34), radius=s * 0.05, fill=dark)
        d.rounded_rectangle(
            (cx - s * 0.15, cy - s * 0.31, cx + s * 0.15, cy + s * 0.31),
            radius=s * 0.03,
            fill=_hsv(rng.random(), 0.5, 0.8),
        )
    elif shape == "laptop":
        d.rounded_rectangle((cx - s * 0.3, cy - s * 0.24, cx + s * 0.3, cy + s * 0.14), radius=s * 0.02, fill=dark)
        d.rectangle((cx - s * 0.27, cy - s * 0.21, cx + s * 0.27, cy + s * 0.11), fill=_hsv(rng.random(), 0.4, 0.85))
        d.polygon(
            [
                (cx - s * 0.38, cy + s * 0.22),
                (cx - s * 0.3, cy + s * 0.14),
                (cx + s * 0.3, cy + s * 0.14),
                (cx + s * 0.38, cy + s * 0.22),
            ],
            fill=color,
        )
    elif shape == "bag":
        d.arc(
            (cx - s * 0.14, cy - s * 0.36, cx + s * 0.14, cy - s * 0.04),
            180,
            360,
            fill=dark,
            width=max(2, int(s * 0.04)),
        )
        d.rounded_rectangle((cx - s * 0.28, cy - s * 0.18, cx + s * 0.28, cy + s * 0.32), radius=s * 0.05, fill=color)
        d.rectangle((cx - s * 0.28, cy - s * 0.06, cx + s * 0.28, cy - s * 0.02), fill=dark)
    elif shape == "watch":
        d.rectangle((cx - s * 0.08, cy - s * 0.38, cx + s * 0.08, cy + s * 0.38), fill=dark)
        d.ellipse((cx - s * 0.18, cy - s * 0.18, cx + s * 0.18, cy + s * 0.18), fill=color)
        d.ellipse((cx - s * 0.14, cy - s * 0.14, cx + s * 0.14, cy + s * 0.14), fill=(245, 245, 240))
        d.line((cx, cy, cx, cy - s * 0.1), fill=(30, 30, 30), width=max(1, int(s * 0.015)))
        d.line((cx, cy, cx + s * 0.07, cy), fill=(30, 30, 30), width=max(1, int(s * 0.015)))
    elif shape == "book":
        d.rectangle((cx - s * 0.22, cy - s * 0.3, cx + s * 0.22, cy + s * 0.32), fill=color)
        d.rectangle((cx - s * 0.22, cy - s * 0.3, cx - s * 0.16, cy + s * 0.32), fill=dark)
        d.rectangle((cx - s * 0.1, cy - s * 0.18, cx + s * 0.16, cy - s * 0.12), fill=light)
        d.rectangle((cx - s * 0.1, cy - s * 0.08, cx + s * 0.1, cy - s * 0.05), fill=light)
    elif shape == "chair":
        d.rectangle((cx - s * 0.2, cy - s * 0.36, cx + s * 0.2, cy - s * 0.02), fill=color)
        d.rectangle((cx - s * 0.24, cy - s * 0.02, cx + s * 0.24, cy + s * 0.06), fill=dark)
        for x in (cx - s * 0.21, cx + s * 0.17):
            d.rectangle((x, cy + s * 0.06, x + s * 0.04, cy + s * 0.34), fill=dark)
    elif shape == "lamp":
        d.polygon(
            [
                (cx - s * 0.2, cy - s * 0.06),
                (cx - s * 0.1, cy - s * 0.34),
                (cx + s * 0.1, cy - s * 0.34),
                (cx + s * 0.2, cy - s * 0.06),
            ],
            fill=color,
        )
        d.rectangle((cx - s * 0.015, cy - s * 0.06, cx + s * 0.015, cy + s * 0.28), fill=dark)
        d.ellipse((cx - s * 0.14, cy + s * 0.26, cx + s * 0.14, cy + s * 0.34), fill=dark)
    else:  # box
        d.polygon(
            [(cx - s * 0.26, cy - s * 0.12), (cx, cy - s * 0.26), (cx + s * 0.26, cy - s * 0.12), (cx, cy + s * 0.02)],
            fill=light,
        )
        d.polygon(
            [(cx - s * 0.26, cy - s * 0.12), (cx, cy + s * 0.02), (cx, cy + s * 0.34), (cx - s * 0.26, cy + s * 0.2)],
            fill=color,
        )
        d.polygon(
            [(cx + s * 0.26, cy - s * 0.12), (cx, cy + s * 0.02), (cx, cy + s * 0.34), (cx + s * 0.26, cy + s * 0.2)],
            fill=dark,
        )
    return img


FOOD_WORDS = {
    "banana": "banana",
    "apple": "apple",
    "strawberr": "strawberry",
    "avocado": "avocado",
    "orange": "orange",
    "carrot": "carrot",
    "spinach": "leaf",
    "lettuce": "leaf",
    "salad": "leaf",
    "tomato": "tomato",
    "potato": "potato",
    "bread": "bread",
    "sourdough": "bread",
    "loaf": "bread",
    "croissant": "croissant",
    "lemon": "lemon",
    "grape": "grape",
    "pepper": "tomato",
    "cake": "cake",
    "pizza": "pizza",
}


def _food_kind(key: str) -> str:
    lowered = key.lower()
    for word, kind in FOOD_WORDS.items():
        if word in lowered:
            return kind
    return "plate"


def _food(w, h, key, rng) -> Image.Image:
    kind = _food_kind(key)
    backdrop = [
        (_hsv(0.08, 0.35, 0.78), _hsv(0.07, 0.45, 0.58)),
        (_hsv(0.1, 0.08, 0.97), _hsv(0.1, 0.12, 0.86)),
        (_hsv(0.55, 0.12, 0.9), _hsv(0.55, 0.2, 0.75)),
    ][rng.integers(0, 3)]
    img = _gradient(w, h, *backdrop)
    d = ImageDraw.Draw(img)
    s = min(w, h)
    cx, cy = w / 2, h / 2
    if kind == "plate" or "bowl" in key or "basket" in key:
        d.ellipse((cx - s * 0.42, cy - s * 0.42, cx + s * 0.42, cy + s * 0.42), fill=(248, 248, 245))
        d.ellipse((cx - s * 0.32, cy - s * 0.32, cx + s * 0.32, cy + s * 0.32), fill=(235, 235, 230))
        for _ in range(5 + rng.integers(0, 6)):
            r = s * (0.05 + 0.08 * rng.random())
            x, y = cx + s * 0.22 * (rng.random() * 2 - 1), cy + s * 0.22 * (rng.random() * 2 - 1)
            d.ellipse((x - r, y - r * 0.8, x + r, y + r * 0.8), fill=_hsv(rng.random() * 0.4, 0.7, 0.8))
        return img
    count = {"banana": 4, "bread": 1, "croissant": 2, "leaf": 9, "grape": 14, "carrot": 5, "cake": 1, "pizza": 1}.get(
        kind, 5
    )
    spots = [(cx + s * 0.26 * (rng.random() * 2 - 1), cy + s * 0.22 * (rng.random() * 2 - 1)) for _ in range(count)]
    if count == 1:
        spots = [(cx, cy)]
    for x, y in spots:
        r = s * (0.13 + 0.05 * rng.random())
        if kind == "banana":
            d.chord((x - r * 1.6, y - r * 1.2, x + r * 1.6, y + r * 1.2), 20, 160, fill=(245, 205, 50))
            d.chord((x - r * 1.6, y - r * 0.9, x + r * 1.6, y + r * 0.7), 20, 160, fill=backdrop[0])
            d.ellipse((x + r * 1.35, y + r * 0.2, x + r * 1.55, y + r * 0.45), fill=(90, 70, 30))
        elif kind in ("apple", "orange", "tomato", "lemon", "grape"):
            color = {
                "apple": _hsv(0.0 if rng.random() < 0.6 else 0.25, 0.75, 0.85),
                "orange": (240, 140, 30),
                "tomato": (220, 45, 35),
                "lemon": (245, 225, 60),
                "grape": (110, 40, 120),
            }[kind]
            r = r * {"tomato": 0.6, "grape": 0.35}.get(kind, 1.0)
            d.ellipse((x - r, y - r, x + r, y + r), fill=color)
            d.ellipse(
                (x - r * 0.5, y - r * 0.6, x - r * 0.1, y - r * 0.25), fill=tuple(min(255, c + 60) for c in color)
            )
            if kind in ("apple", "tomato"):
                d.line(
                    (x, y - r, x + r * 0.2, y - r * 1.35),
                    fill=(90, 60, 30) if kind == "apple" else (40, 120, 40),
                    width=max(1, int(r * 0.15)),
                )
        elif kind == "strawberry":
            r *= 0.8
            d.polygon([(x - r, y - r * 0.5), (x + r, y - r * 0.5), (x, y + r * 1.1)], fill=(215, 30, 50))
            d.ellipse((x - r, y - r, x + r, y), fill=(215, 30, 50))
            d.polygon(
                [(x - r * 0.6, y - r * 0.8), (x, y - r * 0.5), (x + r * 0.6, y - r * 0.8), (x, y - r * 1.2)],
                fill=(50, 140, 50),
            )
        elif kind == "avocado":
            d.ellipse((x - r * 0.8, y - r * 1.1, x + r * 0.8, y + r * 1.1), fill=(60, 90, 30))
            d.ellipse((x - r * 0.65, y - r * 0.9, x + r * 0.65, y + r * 0.95), fill=(200, 215, 110))
            d.ellipse((x - r * 0.3, y - r * 0.1, x + r * 0.3, y + r * 0.5), fill=(120, 75, 40))
        elif kind == "carrot":
            d.polygon([(x - r * 0.25, y - r), (x + r * 0.25, y - r), (x, y + r * 1.3)], fill=(240, 120, 20))
            d.polygon([(x - r * 0.2, y - r), (x, y - r * 1.6), (x + r * 0.2, y - r)], fill=(60, 150, 50))
        elif kind == "leaf":
            d.ellipse(
                (x - r * 0.9, y - r * 0.5, x + r * 0.9, y + r * 0.5), fill=_hsv(0.3 + 0.05 * rng.random(), 0.7, 0.55)
            )
            d.line((x - r * 0.8, y, x + r * 0.8, y), fill=_hsv(0.3, 0.4, 0.75), width=max(1, int(r * 0.08)))
        elif kind == "potato":
            d.ellipse((x - r * 1.1, y - r * 0.75, x + r * 1.1, y + r * 0.75), fill=(185, 145, 95))
            for _ in range(3):
                ex, ey = x + r * (rng.random() - 0.5), y + r * 0.5 * (rng.random() - 0.5)
                d.ellipse((ex - r * 0.06, ey - r * 0.06, ex + r * 0.06, ey + r * 0.06), fill=(130, 95, 60))
        elif kind == "bread":
            r = s * 0.32
            d.chord((x - r * 1.2, y - r * 0.9, x + r * 1.2, y + r * 0.9), 180, 360, fill=(200, 140, 70))
            d.rectangle((x - r * 1.2, y - 1, x + r * 1.2, y + r * 0.25), fill=(185, 125, 60))
            for i in range(3):
                sx = x - r * 0.6 + i * r * 0.6
                d.line(
                    (sx - r * 0.2, y - r * 0.55, sx + r * 0.2, y - r * 0.25),
                    fill=(240, 215, 170),
                    width=max(1, int(r * 0.06)),
                )
        elif kind == "croissant":
            r *= 1.3
            d.chord((x - r, y - r * 0.7, x + r, y + r * 0.9), 190, 350, fill=(215, 150, 60))
            for i in range(4):
                ax = x - r * 0.6 + i * r * 0.4
                d.line((ax, y - r * 0.55, ax + r * 0.1, y - r * 0.05), fill=(175, 110, 40), width=max(1, int(r * 0.06)))
        else:  # cake, pizza
            r = s * 0.34
            d.ellipse((x - r, y - r, x + r, y + r), fill=(240, 200, 120) if kind == "pizza" else (250, 240, 235))
            for _ in range(8):
                ex, ey = x + r * 0.6 * (rng.random() * 2 - 1), y + r * 0.6 * (rng.random() * 2 - 1)
                d.ellipse(
                    (ex - r * 0.08, ey - r * 0.08, ex + r * 0.08, ey + r * 0.08),
                    fill=(200, 40, 40) if kind == "pizza" else _hsv(rng.random(), 0.6, 0.9),
                )
    return img


def _art(w, h, key, rng) -> Image.Image:
    hue = rng.random()
    img = _gradient(w, h, _hsv(hue, 0.55, 0.9), _hsv(hue + 0.15, 0.65, 0.6), horizontal=rng.random() < 0.5)
    d = ImageDraw.Draw(img)
    for _ in range(4 + rng.integers(0, 5)):
        color = _hsv(hue + 0.5 * rng.random(), 0.5 + 0.4 * rng.random(), 0.6 + 0.4 * rng.random())
        x, y, r = w * rng.random(), h * rng.random(), min(w, h) * (0.1 + 0.3 * rng.random())
        kind = rng.integers(0, 3)
        if kind == 0:
            d.ellipse((x - r, y - r, x + r, y + r), fill=color)
        elif kind == 1:
            d.rectangle((x - r, y - r * 0.6, x + r, y + r * 0.6), fill=color)
        else:
            d.polygon([(x, y - r), (x + r, y + r), (x - r, y + r)], fill=color)
    return img


def _pattern(w, h, key, rng) -> Image.Image:
    hue = rng.random()
    img = _gradient(w, h, _hsv(hue, 0.35, 0.55), _hsv(hue + 0.1, 0.5, 0.3))
    d = ImageDraw.Draw(img)
    for i in range(7):
        y = h * (0.15 + 0.12 * i)
        points = [
            (x, y + h * 0.03 * np.sin(x / w * 6.28 * (1 + i % 3) + rng.random() * 6)) for x in np.linspace(0, w, 24)
        ]
        d.line(points, fill=_hsv(hue + 0.05, 0.3, 0.65), width=max(1, int(h * 0.006)))
    return img.filter(ImageFilter.GaussianBlur(1.0))


def _logo(w, h, key, rng) -> Image.Image:
    from .fonts import font

    color = _word_color(key, rng)
    img = Image.new("RGB", (w, h), tuple(min(255, c + 170) for c in color))
    d = ImageDraw.Draw(img)
    s = min(w, h)
    d.ellipse((w / 2 - s * 0.42, h / 2 - s * 0.42, w / 2 + s * 0.42, h / 2 + s * 0.42), fill=color)
    letter = (key[:1] or "A").upper()
    d.text((w / 2, h / 2), letter, font=font("roboto", "bold", int(s * 0.5)), fill=(255, 255, 255), anchor="mm")
    return img


MAKERS = {
    "photo": _photo,
    "avatar": _avatar,
    "product": _product,
    "food": _food,
    "art": _art,
    "pattern": _pattern,
    "logo": _logo,
}


def parse_image(spec: str) -> tuple[str, str]:
    text = str(spec or "").strip()
    kind, _, key = text.partition(":")
    if kind not in MAKERS:
        raise PeriguruError(f"unknown image {text!r}: write kind:key with kind one of {', '.join(KINDS)}")
    return kind, key or kind


def generate(spec: str, width: int, height: int, seed: int = 0) -> Image.Image:
    """The picture for `kind:key` at width x height pixels (RGB)."""
    kind, key = parse_image(spec)
    width, height = max(1, int(width)), max(1, int(height))
    scale = min(1.0, MAX_SIDE / max(width, height))
    sw, sh = max(8, round(width * scale)), max(8, round(height * scale))
    small = MAKERS[kind](sw, sh, key, _rng(kind, key, seed))
    return small if (sw, sh) == (width, height) else small.resize((width, height), Image.BILINEAR)
