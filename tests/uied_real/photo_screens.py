"""Screens with real photographs in them (scikit-learn's sample photos, which every install of
PeriGuru carries): a launcher's home screen of app icons over a photo wallpaper, the same at night,
a page with a photo in a card, a page with a patch of sensor noise. Each comes with the boxes of
what a person would label on it."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from PIL import Image, ImageDraw, ImageFont
from sklearn.datasets import load_sample_image

from periguru.geometry import Box

WIDTH, HEIGHT = 1080, 2340
ROBOTO = "/usr/share/fonts/truetype/roboto/unhinted/RobotoTTF/Roboto-{}.ttf"
ICONS_TTF = "/usr/share/fonts/truetype/material-design-icons-iconfont/MaterialIcons-Regular.ttf"
GLYPHS = (0xE0B0, 0xE158, 0xE8B8, 0xE80D, 0xE88A, 0xE87D, 0xE163, 0xE8B6, 0xE7FD, 0xE838, 0xE3AF, 0xE55F)
NAMES = ("Phone", "Mail", "Settings", "Share", "Home", "Likes", "Send", "Search", "People", "Stars", "Camera", "Maps")
COLOURS = ((52, 120, 246), (234, 67, 53), (52, 168, 83), (251, 188, 5), (155, 81, 224), (0, 150, 136))


@dataclass
class PhotoScreen:
    image: np.ndarray
    icons: list[Box] = field(default_factory=list)
    labels: list[Box] = field(default_factory=list)
    pictures: list[Box] = field(default_factory=list)

    @property
    def labelled(self) -> int:
        return len(self.icons) + len(self.labels) + len(self.pictures)


def photo(name: str = "china.jpg", night: bool = False) -> np.ndarray:
    """A photograph at its own resolution; `night`: darkened as a photo taken at night."""
    pixels = load_sample_image(name).astype(np.float32) / 255.0
    if night:
        pixels = pixels**2.6 * 0.8
    return (pixels * 255).round().astype(np.uint8)


def wallpaper(name: str, night: bool = False) -> np.ndarray:
    """The photo mirrored and tiled over the whole screen at its own scale (no upscaling blur)."""
    tile = photo(name, night)
    tile = np.concatenate([tile, tile[:, ::-1]], axis=1)
    tile = np.concatenate([tile, tile[::-1]], axis=0)
    reps = (HEIGHT // tile.shape[0] + 1, WIDTH // tile.shape[1] + 1, 1)
    return np.ascontiguousarray(np.tile(tile, reps)[:HEIGHT, :WIDTH])


def _text_box(draw: ImageDraw.ImageDraw, xy, text: str, font) -> Box:
    x0, y0, x1, y1 = draw.textbbox(xy, text, font=font, anchor="mt")
    return Box(float(x0), float(y0), float(x1), float(y1))


def home_screen(name: str = "china.jpg", night: bool = False, columns: int = 4, rows: int = 3) -> PhotoScreen:
    """App icons (a white glyph on a coloured rounded square) with their names under them over a
    photo wallpaper, and a dock of four more at the bottom."""
    canvas = Image.fromarray(wallpaper(name, night))
    draw = ImageDraw.Draw(canvas)
    glyphs, label_font = ImageFont.truetype(ICONS_TTF, 96), ImageFont.truetype(ROBOTO.format("Medium"), 36)
    screen = PhotoScreen(np.zeros(0))
    side, step_x = 160, WIDTH // columns
    spots = [(c, 420 + r * 330, True) for r in range(rows) for c in range(columns)]
    spots += [(c, 2010, False) for c in range(columns)]
    for k, (column, top, named) in enumerate(spots):
        cx = column * step_x + step_x // 2
        box = Box(cx - side / 2, top, cx + side / 2, top + side)
        draw.rounded_rectangle(box.rounded(), radius=40, fill=COLOURS[k % len(COLOURS)])
        draw.text((cx, top + side / 2), chr(GLYPHS[k % len(GLYPHS)]), font=glyphs, fill="white", anchor="mm")
        screen.icons.append(box)
        if named:
            name_xy = (cx, top + side + 22)
            draw.text(
                name_xy,
                NAMES[k % len(NAMES)],
                font=label_font,
                fill="white",
                anchor="mt",
                stroke_width=2,
                stroke_fill=(0, 0, 0),
            )
            screen.labels.append(_text_box(draw, name_xy, NAMES[k % len(NAMES)], label_font))
    screen.image = np.asarray(canvas)
    return screen


def page_with_photo(name: str = "flower.jpg", dark: bool = False) -> PhotoScreen:
    """A plain page: a title, the photo in a card, a caption and a button under it."""
    ground, ink = ((18, 18, 18), (235, 235, 235)) if dark else ((250, 250, 250), (30, 30, 30))
    canvas = Image.new("RGB", (WIDTH, HEIGHT), ground)
    draw = ImageDraw.Draw(canvas)
    screen = PhotoScreen(np.zeros(0))
    title = ImageFont.truetype(ROBOTO.format("Medium"), 64)
    body = ImageFont.truetype(ROBOTO.format("Regular"), 44)
    screen.labels.append(_text_box(draw, (WIDTH // 2, 200), "Holiday photos", title))
    draw.text((WIDTH // 2, 200), "Holiday photos", font=title, fill=ink, anchor="mt")
    picture = photo(name)
    x0, y0 = (WIDTH - picture.shape[1]) // 2, 360
    canvas.paste(Image.fromarray(picture), (x0, y0))
    screen.pictures.append(Box(x0, y0, x0 + picture.shape[1], y0 + picture.shape[0]))
    caption_xy = (WIDTH // 2, y0 + picture.shape[0] + 60)
    draw.text(caption_xy, "A flower in the garden", font=body, fill=ink, anchor="mt")
    screen.labels.append(_text_box(draw, caption_xy, "A flower in the garden", body))
    button = Box(340, 1100, 740, 1232)
    draw.rounded_rectangle(button.rounded(), radius=66, fill=(26, 115, 232))
    draw.text((540, 1166), "Share", font=body, fill="white", anchor="mm")
    screen.icons.append(button)
    screen.image = np.asarray(canvas)
    return screen


def page_with_noise(sigma: float = 14.0, seed: int = 0) -> PhotoScreen:
    """A grey page whose middle is a patch of sensor noise (a camera's dark frame), a title above."""
    canvas = Image.new("RGB", (WIDTH, HEIGHT), (128, 128, 128))
    draw = ImageDraw.Draw(canvas)
    screen = PhotoScreen(np.zeros(0))
    title = ImageFont.truetype(ROBOTO.format("Medium"), 64)
    draw.text((WIDTH // 2, 200), "Preview", font=title, fill=(255, 255, 255), anchor="mt")
    screen.labels.append(_text_box(draw, (WIDTH // 2, 200), "Preview", title))
    pixels = np.asarray(canvas).astype(np.float32)
    noise = np.random.default_rng(seed).normal(0.0, sigma, (1200, 900, 1))
    pixels[500:1700, 90:990] += noise
    screen.image = pixels.clip(0, 255).round().astype(np.uint8)
    return screen
