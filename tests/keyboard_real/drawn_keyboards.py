"""Real-looking soft keyboards drawn with PIL under a small app screen: rounded keys with gaps between
them (Gboard, AnySoftKeyboard), letters with no key shapes (Simple Keyboard), a strip of suggestions or
tools on the panel, other scripts; and screens that are no keyboard (a grid of icons, a paragraph)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from periguru.geometry import Box

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
QWERTY = ["qwertyuiop", "asdfghjkl", "zxcvbnm"]
ARABIC = ["ضصثقفغعهخحج", "شسيبلاتنمكط", "ئءؤرلاىةوزظ"]
CYRILLIC = ["йцукенгшщзх", "фывапролджэ", "ячсмитьбю"]

LIGHT = {"app": (250, 250, 252), "ink": (30, 30, 40), "panel": (228, 229, 234), "key": (255, 255, 255)}
DARK = {"app": (18, 19, 24), "ink": (225, 226, 232), "panel": (33, 34, 40), "key": (62, 64, 72)}


@dataclass
class Drawn:
    image: np.ndarray
    panel: Box | None  # the keyboard's panel as drawn (None: no keyboard)
    strip: Box | None = None  # the strip of suggestions or tools on the panel
    keys_bottom: float = 0.0  # the bottom of the space bar's row


def _font(size: int) -> ImageFont.FreeTypeFont:
    return ImageFont.truetype(FONT, size)


def _app(draw: ImageDraw.ImageDraw, width: int, colours: dict, bottom: int) -> None:
    """A title bar, a few lines of text and a text field with a send button, down to `bottom`."""
    u = width / 360
    draw.rectangle((0, 0, width, 56 * u), fill=colours["panel"])
    draw.text((16 * u, 28 * u), "Messages", font=_font(int(20 * u)), fill=colours["ink"], anchor="lm")
    for i, line in enumerate(["Are we still on for tonight?", "Yes, at eight", "See you there"]):
        draw.text((16 * u, (90 + 36 * i) * u), line, font=_font(int(15 * u)), fill=colours["ink"])
    field_top = bottom - 64 * u
    draw.rounded_rectangle(
        (8 * u, field_top, 290 * u, bottom - 8 * u), radius=24 * u, fill=colours["panel"], outline=colours["ink"]
    )
    draw.text((28 * u, field_top + 28 * u), "Type a message", font=_font(int(15 * u)), fill=colours["ink"], anchor="lm")
    draw.ellipse((300 * u, field_top, 352 * u, bottom - 8 * u), fill=colours["ink"])


def keyboard_screen(
    width: int = 720,
    height: int = 1280,
    colours: dict = LIGHT,
    rows: list[str] = QWERTY,
    keys: bool = True,
    strip: bool = False,
    number_row: bool = False,
) -> Drawn:
    """A messaging screen with a keyboard open at the bottom: `keys` draws rounded keys with gaps,
    otherwise only the letters; `strip` a row of suggestions over the keys, on the panel's colour."""
    image = Image.new("RGB", (width, height), colours["app"])
    draw = ImageDraw.Draw(image)
    u = width / 360
    rows = (["1234567890"] if number_row else []) + rows
    columns = max(len(r) for r in rows)
    pitch, row_pitch = width / columns, 54 * u
    strip_h = 40 * u if strip else 0
    panel_top = height - 48 * u - (len(rows) + 1) * row_pitch - strip_h - 6 * u
    _app(draw, width, colours, int(panel_top))
    draw.rectangle((0, panel_top, width, height), fill=colours["panel"])
    strip_box = None
    if strip:
        for i, word in enumerate(["the", "tonight", "there"]):
            x = width * (i + 0.5) / 3
            draw.text((x, panel_top + strip_h / 2), word, font=_font(int(15 * u)), fill=colours["ink"], anchor="mm")
        strip_box = Box(0, panel_top, width, panel_top + strip_h)
    top = panel_top + strip_h + 6 * u
    font = _font(int(22 * u))
    for r, letters in enumerate(rows + [""]):
        y = top + r * row_pitch
        if not letters:  # the bottom row: ?123, comma, the space bar, full stop, enter
            cells = [(0.0, 1.5, "?123"), (1.5, 2.5, ","), (2.5, 7.5, ""), (7.5, 8.5, "."), (8.5, 10.0, "⏎")]
            for a, b, label in cells:
                x0, x1 = a * pitch * columns / 10 + 3 * u, b * pitch * columns / 10 - 3 * u
                if keys or not label:
                    draw.rounded_rectangle((x0, y, x1, y + 46 * u), radius=6 * u, fill=colours["key"])
                draw.text(((x0 + x1) / 2, y + 23 * u), label, font=_font(int(15 * u)), fill=colours["ink"], anchor="mm")
            continue
        offset = (width - len(letters) * pitch) / 2
        for i, letter in enumerate(letters):
            x = offset + i * pitch
            if keys:
                draw.rounded_rectangle((x + 3 * u, y, x + pitch - 3 * u, y + 46 * u), radius=6 * u, fill=colours["key"])
            draw.text((x + pitch / 2, y + 23 * u), letter, font=font, fill=colours["ink"], anchor="mm")
    panel = Box(0, panel_top, width, height)
    return Drawn(np.asarray(image).copy(), panel, strip_box, top + len(rows) * row_pitch + 46 * u)


def icon_grid_screen(
    width: int = 720, height: int = 1280, columns: int = 10, colours: dict = LIGHT, top: float = 0.0
) -> Drawn:
    """Small round icons in a regular grid from `top` (of the height) down, a number under each: no
    keyboard."""
    image = Image.new("RGB", (width, height), colours["app"])
    draw = ImageDraw.Draw(image)
    cell = width / columns
    for r in range(int(height * (1 - top) / (cell * 1.3))):
        for c in range(columns):
            cx, cy = (c + 0.5) * cell, top * height + (r + 0.5) * cell * 1.3
            draw.ellipse((cx - cell * 0.3, cy - cell * 0.3, cx + cell * 0.3, cy + cell * 0.3), fill=colours["ink"])
            draw.text((cx, cy + cell * 0.45), str(r * columns + c), font=_font(12), fill=colours["ink"], anchor="mm")
    return Drawn(np.asarray(image).copy(), None)


def paragraph_screen(width: int = 720, height: int = 1280, colours: dict = LIGHT) -> Drawn:
    """Lines of text and a row of buttons filling the bottom half: no keyboard."""
    image = Image.new("RGB", (width, height), colours["app"])
    draw = ImageDraw.Draw(image)
    text = "the quick brown fox jumps over a lazy dog and then it runs far away into the woods " * 3
    for i in range(14):
        line = text[i * 7 : i * 7 + 48]
        draw.text((24, height / 2 + i * 40), line, font=_font(26), fill=colours["ink"])
    return Drawn(np.asarray(image).copy(), None)
