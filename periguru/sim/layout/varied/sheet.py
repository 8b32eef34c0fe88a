"""The page a varied training screen is drawn on: a PIL image, its ground truth (detector class and box
for every element drawn) and drawing helpers that label what they draw.

Classes are the `yolov5` detector's (periguru.perception.yolo.classes.CLASSES); boxes are in screen
pixels, clipped to the screen; an element smaller than 4 dp on a side is drawn but not labelled (the
perception benchmark's rule)."""

from __future__ import annotations

import colorsys
import random
from dataclasses import dataclass, field

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ....geometry import Box
from ...render import font_catalog, fonts, images
from ...render.icons import icon_codepoints
from ...render.wallpapers import wallpaper
from .words import pick_script

DP_WIDTH = 411.43  # a phone's width in dp
MIN_DP = 4.0
GLYPHS = [
    "search",
    "menu",
    "arrow_back",
    "close",
    "more_vert",
    "more_horiz",
    "favorite",
    "favorite_border",
    "share",
    "home",
    "person",
    "settings",
    "notifications",
    "shopping_cart",
    "add",
    "delete",
    "edit",
    "star",
    "star_border",
    "chat",
    "mail",
    "phone",
    "camera_alt",
    "photo",
    "mic",
    "place",
    "schedule",
    "info",
    "help",
    "lock",
    "visibility",
    "bookmark",
    "bookmark_border",
    "thumb_up",
    "send",
    "refresh",
    "download",
    "filter_list",
    "sort",
    "play_arrow",
    "pause",
    "skip_next",
    "wifi",
    "bluetooth",
    "battery_full",
    "signal_cellular_alt",
    "location_on",
    "calendar_today",
    "music_note",
    "videocam",
    "map",
    "language",
    "flight",
    "local_cafe",
    "restaurant",
    "account_circle",
    "chevron_right",
    "expand_more",
    "keyboard_arrow_down",
    "check",
    "apps",
    "grid_view",
    "qr_code_scanner",
]


def _hsv(h: float, s: float, v: float) -> tuple[int, int, int]:
    r, g, b = colorsys.hsv_to_rgb(h % 1.0, min(max(s, 0.0), 1.0), min(max(v, 0.0), 1.0))
    return int(r * 255), int(g * 255), int(b * 255)


@dataclass
class Palette:
    background: tuple
    surface: tuple
    text: tuple
    muted: tuple
    accent: tuple
    on_accent: tuple
    divider: tuple
    dark: bool

    @classmethod
    def random(cls, rng: random.Random, dark: bool) -> Palette:
        hue = rng.random()
        accent = _hsv(hue, rng.uniform(0.5, 0.9), rng.uniform(0.55, 0.95))
        if dark:
            base = rng.randint(0, 40)
            return cls(
                (base, base, base + rng.randint(0, 12)),
                (base + 22, base + 22, base + 26),
                (235, 235, 235),
                (160, 160, 165),
                accent,
                (255, 255, 255) if sum(accent) < 500 else (20, 20, 20),
                (base + 40, base + 40, base + 44),
                True,
            )
        base = rng.randint(236, 255)
        tint = _hsv(hue, rng.uniform(0, 0.08), base / 255)
        return cls(
            tint,
            (255, 255, 255) if rng.random() < 0.7 else _hsv(hue, 0.05, 0.97),
            (rng.randint(10, 40),) * 3,
            (110, 110, 118),
            accent,
            (255, 255, 255) if sum(accent) < 560 else (20, 20, 20),
            (218, 218, 222),
            False,
        )


@dataclass
class Sheet:
    width: int
    height: int
    rng: random.Random
    dark: bool = False
    density: float = 1.0  # < 1: denser (smaller) content, > 1: larger
    palette: Palette = field(init=False)
    image: Image.Image = field(init=False)
    labels: list[tuple[str, Box]] = field(default_factory=list, init=False)

    def __post_init__(self) -> None:
        self.palette = Palette.random(self.rng, self.dark)
        self.image = Image.new("RGB", (self.width, self.height), self.palette.background)
        self.draw = ImageDraw.Draw(self.image)
        self.np_rng = np.random.default_rng(self.rng.randrange(1 << 30))
        self.unit = self.width / DP_WIDTH * self.density
        self.script = pick_script(self.rng)
        self.family = self.rng.choice(font_catalog.families("latin"))
        foreign = font_catalog.families(self.script) if self.script != "latin" else []
        self.foreign = self.rng.choice(foreign) if foreign else None

    # ------------------------------------------------------------ units and truth
    def dp(self, value: float) -> float:
        return value * self.unit

    def label(self, cls: str, box: Box) -> Box | None:
        x0, y0 = max(0.0, box.x0), max(0.0, box.y0)
        x1, y1 = min(float(self.width), box.x1), min(float(self.height), box.y1)
        least = MIN_DP * self.width / DP_WIDTH
        if x1 - x0 < least or y1 - y0 < least:
            return None
        clipped = Box(round(x0), round(y0), round(x1), round(y1))
        self.labels.append((cls, clipped))
        return clipped

    def set_background(self, pixels: np.ndarray) -> None:
        self.image.paste(Image.fromarray(pixels, "RGB"), (0, 0))

    # ------------------------------------------------------------ text
    def font(self, size_dp: float, bold: bool = False, script: str = "latin") -> ImageFont.FreeTypeFont:
        family = self.foreign if script != "latin" and self.foreign is not None else self.family
        return font_catalog.face(family, bold, round(self.dp(size_dp)))

    def text(
        self,
        x: float,
        y: float,
        text: str,
        size_dp: float,
        color=None,
        bold: bool = False,
        anchor: str = "la",
        max_width: float | None = None,
        script: str | None = None,
        cls: str | None = "Text",
    ) -> Box | None:
        """Draws one line (cut at a word to fit `max_width`) and labels it `cls` (None: not labelled)."""
        script = script or ("latin" if self.foreign is None or self.rng.random() < 0.6 else self.script)
        face = self.font(size_dp, bold, script)
        text = self._fitted(text, face, max_width)
        if not text:
            return None
        direction = "rtl" if script in ("arabic", "hebrew") else None
        try:
            ink = self.draw.textbbox((x, y), text, font=face, anchor=anchor, direction=direction)
        except (KeyError, ValueError):  # no layout engine for that direction: draw left to right
            direction = None
            ink = self.draw.textbbox((x, y), text, font=face, anchor=anchor)
        self.draw.text((x, y), text, font=face, fill=color or self.palette.text, anchor=anchor, direction=direction)
        pad_y, pad_x = 0.12 * face.size, 0.03 * face.size
        box = Box(ink[0] - pad_x, ink[1] - pad_y, ink[2] + pad_x, ink[3] + pad_y)
        return self.label(cls, box) if cls else box

    def _fitted(self, text: str, face, max_width: float | None) -> str:
        if max_width is None or face.getlength(text) <= max_width:
            return text
        words = text.split(" ")
        while len(words) > 1 and face.getlength(" ".join(words)) > max_width:
            words.pop()
        kept = " ".join(words)
        while kept and face.getlength(kept) > max_width:
            kept = kept[:-1]
        return kept.strip()

    def paragraph(
        self, x: float, y: float, width: float, text: str, size_dp: float, lines: int, color=None
    ) -> Box | None:
        """Up to `lines` wrapped lines, labelled as one Text."""
        face = self.font(size_dp)
        line_height = face.size * self.rng.uniform(1.2, 1.5)
        words, rows, current = text.split(" "), [], ""
        for word in words:
            candidate = f"{current} {word}".strip()
            if face.getlength(candidate) > width and current:
                rows.append(current)
                current = word
                if len(rows) == lines:
                    break
            else:
                current = candidate
        if current and len(rows) < lines:
            rows.append(current)
        boxes = [
            self.text(x, y + i * line_height, row, size_dp, color, script="latin", max_width=width, cls=None)
            for i, row in enumerate(rows)
        ]
        boxes = [b for b in boxes if b is not None]
        if not boxes:
            return None
        return self.label("Text", Box(min(b.x0 for b in boxes), boxes[0].y0, max(b.x1 for b in boxes), boxes[-1].y1))

    # ------------------------------------------------------------ shapes, icons, pictures
    def rect(self, box: Box, fill, radius: float = 0.0, outline=None, width: int = 0) -> None:
        self.draw.rounded_rectangle(
            (box.x0, box.y0, box.x1 - 1, box.y1 - 1), radius=max(0, radius), fill=fill, outline=outline, width=width
        )

    def icon(self, cx: float, cy: float, size_dp: float, color=None, name: str | None = None, cls: str = "Icon"):
        """A Material glyph centred at (cx, cy), labelled by its ink box."""
        name = name or self.rng.choice(GLYPHS)
        char = icon_codepoints().get(name) or icon_codepoints()["star"]
        face = fonts.icon_font(round(self.dp(size_dp)))
        ink = self.draw.textbbox((cx, cy), char, font=face, anchor="mm")
        self.draw.text((cx, cy), char, font=face, fill=color or self.palette.text, anchor="mm")
        if ink[2] <= ink[0]:
            return None
        return self.label(cls, Box(*ink))

    def picture(self, box: Box, kind: str | None = None, radius: float = 0.0, circle: bool = False, cls="Image"):
        kind = kind or self.rng.choice(("photo", "photo", "art", "food", "product", "pattern", "avatar", "texture"))
        w, h = max(1, round(box.width)), max(1, round(box.height))
        if kind == "texture":  # a photo-like texture: noise, bokeh, a night sky, soft blobs
            texture = self.rng.choice(("noise", "bokeh", "night", "blobs", "radial"))
            picture = Image.fromarray(wallpaper(self.np_rng, w, h, self.rng.random() < 0.4, texture), "RGB")
        else:
            picture = images.generate(f"{kind}:varied-{self.rng.randrange(1 << 30)}", w, h, self.rng.randrange(1000))
        mask = None
        if circle or radius > 0.5:
            mask = Image.new("L", (w, h), 0)
            d = ImageDraw.Draw(mask)
            if circle:
                d.ellipse((0, 0, w - 1, h - 1), fill=255)
            else:
                d.rounded_rectangle((0, 0, w - 1, h - 1), radius=radius, fill=255)
        self.image.paste(picture, (round(box.x0), round(box.y0)), mask)
        return self.label(cls, Box(round(box.x0), round(box.y0), round(box.x0) + w, round(box.y0) + h)) if cls else box

    def paste(self, picture: Image.Image, x: float, y: float) -> Box:
        at = (round(x), round(y))
        self.image.paste(picture, at, picture if picture.mode == "RGBA" else None)
        return Box(at[0], at[1], at[0] + picture.size[0], at[1] + picture.size[1])

    def pixels(self) -> np.ndarray:
        return np.asarray(self.image, np.uint8).copy()
