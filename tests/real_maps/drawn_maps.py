"""Real-looking screens drawn with OpenCV and PIL: a map (flat land, water and parks, roads as thin
lines at many angles, place names scattered in several sizes, some of them rotated, a zoom button on
its right side) under a title bar and over a list of details; and a plain settings screen of text."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from periguru.geometry import Box

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
PLACES = [
    "Harbour",
    "Kelston",
    "Old Mill",
    "Riverside",
    "Ashby",
    "North Park",
    "Bramley",
    "Quayside",
    "Fenwick",
    "Upton",
    "Marsh End",
    "Dunmore",
    "Eastgate",
    "Holloway",
]
INK = (40, 40, 48)


@dataclass
class Drawn:
    image: np.ndarray
    map_box: Box | None  # the map as drawn (None: no map)
    zoom: Box | None = None  # the zoom button laid over the map
    cards: tuple[Box, ...] = ()  # the pictures of a grid


def _font(size: int) -> ImageFont.FreeTypeFont:
    return ImageFont.truetype(FONT, size)


def _rotated_word(picture: Image.Image, text: str, centre: tuple[int, int], size: int, angle: float) -> None:
    font = _font(size)
    left, top, right, bottom = font.getbbox(text)
    word = Image.new("RGBA", (right + 8, bottom + 8), (0, 0, 0, 0))
    ImageDraw.Draw(word).text((4, 4), text, font=font, fill=(*INK, 255))
    word = word.rotate(angle, expand=True, resample=Image.BICUBIC)
    picture.alpha_composite(word, (centre[0] - word.width // 2, centre[1] - word.height // 2))


def map_screen(width: int = 1080, height: int = 2340, seed: int = 0) -> Drawn:
    rng = np.random.default_rng(seed)
    u = width / 360
    image = np.full((height, width, 3), 250, np.uint8)
    top, bottom = int(80 * u), int(560 * u)
    land = image[top:bottom]
    land[:] = (238, 234, 223)
    h, w = land.shape[:2]
    water = np.array(
        [
            [0, int(0.62 * h)],
            [int(0.35 * w), int(0.55 * h)],
            [int(0.7 * w), int(0.8 * h)],
            [w, int(0.7 * h)],
            [w, h],
            [0, h],
        ]
    )
    cv2.fillPoly(land, [water], (170, 200, 240))
    for _ in range(5):  # parks
        cx, cy = int(rng.uniform(0.1, 0.9) * w), int(rng.uniform(0.1, 0.5) * h)
        cv2.ellipse(
            land,
            (cx, cy),
            (int(rng.uniform(30, 70) * u), int(rng.uniform(15, 40) * u)),
            float(rng.uniform(0, 180)),
            0,
            360,
            (200, 228, 190),
            -1,
        )
    for _ in range(60):  # minor streets: thin grey lines in two skewed directions, as a town's grid
        angle = rng.choice([0.45, 2.1]) + rng.uniform(-0.1, 0.1)
        x0, y0 = int(rng.uniform(0, 1) * w), int(rng.uniform(0, 0.6) * h)
        x1, y1 = int(x0 + np.cos(angle) * 0.5 * w), int(y0 + np.sin(angle) * 0.5 * w)
        cv2.line(land, (x0, y0), (x1, y1), (214, 212, 206), max(1, int(u)), cv2.LINE_AA)
    for _ in range(14):  # roads: a grey casing under a white or yellow fill, at any angle
        x0, y0 = int(rng.uniform(-0.2, 1.2) * w), int(rng.uniform(-0.2, 1.2) * h)
        angle = rng.uniform(0, np.pi)
        length = rng.uniform(0.5, 1.5) * w
        x1, y1 = int(x0 + np.cos(angle) * length), int(y0 + np.sin(angle) * length)
        thick = int(rng.choice([2, 3, 5]) * u)
        cv2.line(land, (x0, y0), (x1, y1), (190, 190, 190), thick + 2, cv2.LINE_AA)
        cv2.line(
            land, (x0, y0), (x1, y1), (255, 255, 255) if rng.random() < 0.7 else (250, 225, 150), thick, cv2.LINE_AA
        )
    picture = Image.fromarray(image).convert("RGBA")
    draw = ImageDraw.Draw(picture)
    spots = [
        (0.12, 0.08),
        (0.55, 0.1),
        (0.3, 0.22),
        (0.78, 0.26),
        (0.1, 0.38),
        (0.5, 0.4),
        (0.2, 0.54),
        (0.66, 0.52),
        (0.4, 0.68),
        (0.84, 0.64),
        (0.15, 0.82),
        (0.6, 0.9),
        (0.36, 0.3),
        (0.72, 0.4),
    ]
    for i, (place, (fx, fy)) in enumerate(zip(PLACES, spots)):
        centre = (int(fx * w + rng.uniform(-8, 8) * u), int(top + fy * h + rng.uniform(-6, 6) * u))
        size = int(rng.choice([10, 11, 13, 15]) * u)
        if i % 4 == 3:
            _rotated_word(picture, place, centre, size, float(rng.choice([-35, 30, 60])))
        else:
            draw.text(centre, place, font=_font(size), fill=INK, anchor="mm")
    zoom = Box(width - 60 * u, bottom - 60 * u, width - 16 * u, bottom - 16 * u)
    draw.ellipse(zoom.rounded(), fill=(255, 255, 255), outline=(200, 200, 200))
    cx, cy = zoom.center.x, zoom.center.y
    draw.line((cx - 9 * u, cy, cx + 9 * u, cy), fill=INK, width=int(2 * u))
    draw.line((cx, cy - 9 * u, cx, cy + 9 * u), fill=INK, width=int(2 * u))
    draw.rectangle((0, 0, width, top), fill=(250, 250, 250))
    draw.text((16 * u, 40 * u), "Nearby places", font=_font(int(20 * u)), fill=INK, anchor="lm")
    for i, line in enumerate(["Harbour Road 12, Kelston", "Open today until 18:00", "Add a photo of this place"]):
        draw.text((16 * u, (580 + 36 * i) * u), line, font=_font(int(15 * u)), fill=INK)
    return Drawn(np.ascontiguousarray(np.asarray(picture.convert("RGB"))), Box(0, top, width, bottom), zoom)


def settings_screen(width: int = 1080, height: int = 2340) -> Drawn:
    """Rows of a title and a grey summary under a title bar: text in rows and shared margins."""
    u = width / 360
    picture = Image.new("RGB", (width, height), (250, 250, 250))
    draw = ImageDraw.Draw(picture)
    draw.text((16 * u, 40 * u), "Settings", font=_font(int(20 * u)), fill=INK, anchor="lm")
    rows = [
        ("Network", "Wi-Fi, mobile data"),
        ("Display", "Dark theme, font size"),
        ("Sound", "Volume, ring"),
        ("Storage", "52% used"),
        ("Battery", "80%, about 9 hours"),
        ("Apps", "Recent apps"),
        ("Privacy", "Permissions"),
        ("Location", "On, 3 apps"),
        ("About", "Model, version"),
    ]
    for i, (title, summary) in enumerate(rows):
        y = (96 + 64 * i) * u
        draw.text((56 * u, y), title, font=_font(int(16 * u)), fill=INK)
        draw.text((56 * u, y + 24 * u), summary, font=_font(int(13 * u)), fill=(110, 110, 118))
        draw.ellipse((16 * u, y + 6 * u, 36 * u, y + 26 * u), outline=INK, width=int(2 * u))
    return Drawn(np.asarray(picture), None)


def picture_grid_screen(width: int = 1080, height: int = 2340) -> Drawn:
    """Four map-like drawings as cards of a 2 x 2 grid on a dark page, each with its own caption:
    pictures boxed one by one, not one map."""
    u = width / 360
    whole = map_screen(width, height, seed=3).image
    image = np.full((height, width, 3), 24, np.uint8)
    card, gap, top = int(160 * u), int(12 * u), int(90 * u)
    cards = []
    for row in range(2):
        for col in range(2):
            x, y = int(gap + col * (card + gap)), int(top + row * (card + 40 * u))
            image[y : y + card, x : x + card] = whole[int(260 * u) - card // 2 :][:card, x : x + card]
            cards.append(Box(x, y, x + card, y + card))
    return Drawn(image, None, cards=tuple(cards))
