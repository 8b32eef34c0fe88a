"""Phone-like screens drawn with PIL (Roboto text, Material icon glyphs) and their ground truth.

Independent of the simulated phone on purpose: these screens pin down perception's behaviour on
pictures whose every element we placed ourselves, at any resolution and in light or dark themes.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from periguru.geometry import Box

ROBOTO = "/usr/share/fonts/truetype/roboto/unhinted/RobotoTTF/Roboto-{}.ttf"
ICONS_TTF = "/usr/share/fonts/truetype/material-design-icons-iconfont/MaterialIcons-Regular.ttf"
GLYPHS = {
    "menu": 0xE5D2,
    "search": 0xE8B6,
    "more_vert": 0xE5D4,
    "star": 0xE838,
    "person": 0xE7FD,
    "call": 0xE0B0,
    "mail": 0xE158,
    "settings": 0xE8B8,
    "share": 0xE80D,
    "home": 0xE88A,
    "favorite": 0xE87D,
    "send": 0xE163,
    "wifi": 0xE63E,
    "battery_full": 0xE1A4,
    "signal_cellular_4_bar": 0xE1C8,
    "check_box": 0xE834,
    "arrow_back": 0xE5C4,
    "add": 0xE145,
}

THEMES = {
    "light": {
        "bg": (255, 255, 255),
        "fg": (33, 33, 33),
        "dim": (117, 117, 117),
        "bar": (98, 0, 238),
        "on_bar": (255, 255, 255),
        "accent": (3, 169, 244),
        "line": (224, 224, 224),
        "key": (240, 240, 240),
        "kbd": (210, 213, 219),
    },
    "dark": {
        "bg": (18, 18, 18),
        "fg": (236, 236, 236),
        "dim": (160, 160, 160),
        "bar": (40, 40, 48),
        "on_bar": (236, 236, 236),
        "accent": (187, 134, 252),
        "line": (60, 60, 60),
        "key": (70, 70, 70),
        "kbd": (40, 40, 40),
    },
    "teal": {
        "bg": (250, 250, 245),
        "fg": (20, 40, 40),
        "dim": (96, 110, 110),
        "bar": (0, 121, 107),
        "on_bar": (255, 255, 255),
        "accent": (255, 87, 34),
        "line": (210, 220, 215),
        "key": (235, 240, 238),
        "kbd": (200, 210, 205),
    },
}
NAMES = [
    "Alice Johnson",
    "Bob Martinez",
    "Carla Weiss",
    "Daniel Okafor",
    "Emma Lindqvist",
    "Farid Haddad",
    "Grace Chen",
    "Hugo Moreau",
    "Irene Rossi",
    "Jonas Becker",
]
NOTES = [
    "See you at noon",
    "Sent the photos",
    "Call me back later",
    "Meeting moved to 3 pm",
    "Thanks for the help",
    "Where are you now",
    "Dinner on Friday",
    "Package delivered",
]


@dataclass
class Truth:
    cls: str
    box: Box
    text: str = ""
    group: int | None = None  # list index of the list item it belongs to


@dataclass
class Painted:
    image: np.ndarray
    truth: list[Truth] = field(default_factory=list)
    list_items: list[Box] = field(default_factory=list)
    keyboard: Box | None = None
    status_bar: Box | None = None


class Painter:
    def __init__(self, width=1080, height=2340, theme="light", seed=0):
        self.w, self.h, self.s = width, height, width / 1080
        self.t = THEMES[theme]
        self.rng = random.Random(seed)
        self.img = Image.new("RGB", (width, height), self.t["bg"])
        self.draw = ImageDraw.Draw(self.img)
        self.out = Painted(image=None)
        self._fonts: dict = {}

    def px(self, value: float) -> int:
        return int(round(value * self.s))

    def font(self, size: float, weight="Regular"):
        key = (self.px(size), weight)
        if key not in self._fonts:
            self._fonts[key] = ImageFont.truetype(ROBOTO.format(weight), key[0])
        return self._fonts[key]

    def icon_font(self, size: float):
        key = (self.px(size), "icons")
        if key not in self._fonts:
            self._fonts[key] = ImageFont.truetype(ICONS_TTF, key[0])
        return self._fonts[key]

    # ---------------------------------------------------------------- primitives

    def text(self, x, y, words, size=42, color=None, weight="Regular", record=True, cls="Text", group=None) -> Box:
        font = self.font(size, weight)
        self.draw.text((x, y), words, font=font, fill=color or self.t["fg"])
        box = Box(*self.draw.textbbox((x, y), words, font=font))
        if record:
            self.out.truth.append(Truth(cls, box, words, group))
        return box

    def icon(self, cx, cy, name, size=72, color=None, record=True, group=None) -> Box:
        font = self.icon_font(size)
        glyph = chr(GLYPHS[name])
        self.draw.text((cx, cy), glyph, font=font, fill=color or self.t["fg"], anchor="mm")
        box = Box(*self.draw.textbbox((cx, cy), glyph, font=font, anchor="mm"))
        if record:
            self.out.truth.append(Truth("Icon", box, "", group))
        return box

    # ---------------------------------------------------------------- widgets

    def status_bar(self):
        height = self.px(84)
        self.text(self.px(48), self.px(20), "12:30", size=38, color=self.t["fg"], record=False)
        for i, name in enumerate(("battery_full", "signal_cellular_4_bar", "wifi")):
            self.icon(self.w - self.px(60 + 70 * i), height // 2, name, size=48, record=False)
        self.out.status_bar = Box(0, 0, self.w, height)
        return height

    def app_bar(self, y, title):
        height = self.px(168)
        self.draw.rectangle((0, y, self.w, y + height), fill=self.t["bar"])
        self.out.truth.append(Truth("UpperTaskBar", Box(0, y, self.w, y + height)))
        color = self.t["on_bar"]
        self.icon(self.px(84), y + height // 2, "menu", color=color)
        self.text(self.px(180), y + self.px(56), title, size=56, color=color, weight="Medium")
        self.icon(self.w - self.px(204), y + height // 2, "search", color=color)
        self.icon(self.w - self.px(84), y + height // 2, "more_vert", color=color)
        return y + height

    def contact_list(self, y, count, row=200):
        row = self.px(row)
        for i in range(count):
            top = y + i * row
            group = i
            r = self.px(60)
            cx, cy = self.px(48) + r, top + row // 2
            self.draw.ellipse((cx - r, cy - r, cx + r, cy + r), fill=self.t["accent"])
            self.out.truth.append(Truth("Icon", Box(cx - r, cy - r, cx + r + 1, cy + r + 1), "", group))
            self.icon(cx, cy, "person", size=80, color=self.t["bg"], record=False)
            name, note = NAMES[i % len(NAMES)], NOTES[(i * 3) % len(NOTES)]
            self.text(self.px(210), top + self.px(40), name, size=48, group=group)
            self.text(self.px(210), top + self.px(112), note, size=38, color=self.t["dim"], group=group)
            self.icon(self.w - self.px(90), cy, "star", size=64, color=self.t["dim"], group=group)
            self.out.list_items.append(Box(0, top, self.w, top + row))
            self.draw.line(
                (self.px(210), top + row - 1, self.w, top + row - 1), fill=self.t["line"], width=max(1, self.px(2))
            )
        return y + count * row

    def button(self, x, y, label, filled=True, width=360, height=132):
        w, h = self.px(width), self.px(height)
        box = Box(x, y, x + w, y + h)
        if filled:
            self.draw.rounded_rectangle(box.rounded(), radius=self.px(20), fill=self.t["accent"])
            color = self.t["bg"]
        else:
            self.draw.rounded_rectangle(
                box.rounded(), radius=self.px(20), outline=self.t["accent"], width=max(1, self.px(4))
            )
            color = self.t["accent"]
        font = self.font(44, "Medium")
        self.draw.text(
            ((box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2), label.upper(), font=font, fill=color, anchor="mm"
        )
        self.out.truth.append(Truth("TextButton", Box(box.x0, box.y0, box.x1 + 1, box.y1 + 1), label.upper()))
        return box

    def edit_text(self, y, hint):
        x0, x1, h = self.px(48), self.w - self.px(48), self.px(150)
        self.draw.rounded_rectangle(
            (x0, y, x1, y + h), radius=self.px(12), outline=self.t["dim"], width=max(1, self.px(3))
        )
        font = self.font(44)
        self.draw.text((x0 + self.px(40), y + h / 2), hint, font=font, fill=self.t["dim"], anchor="lm")
        self.out.truth.append(Truth("EditText", Box(x0, y, x1 + 1, y + h + 1), hint))
        return y + h

    def switch_row(self, y, label, on=True):
        h = self.px(150)
        self.text(self.px(48), y + self.px(48), label, size=46)
        tw, th = self.px(120), self.px(56)
        x1 = self.w - self.px(60)
        x0, ty = x1 - tw, y + (h - th) // 2
        track = self.t["accent"] if on else self.t["line"]
        self.draw.rounded_rectangle((x0, ty, x1, ty + th), radius=th // 2, fill=track)
        r = self.px(38)
        cx = x1 - th // 2 if on else x0 + th // 2
        self.draw.ellipse(
            (cx - r, ty + th // 2 - r, cx + r, ty + th // 2 + r), fill=(250, 250, 250), outline=self.t["dim"]
        )
        box = Box(min(x0, cx - r), ty + th // 2 - r, max(x1, cx + r) + 1, ty + th // 2 + r + 1)
        self.out.truth.append(Truth("Switch", box))
        return y + h

    def keyboard(self):
        rows = ["qwertyuiop", "asdfghjkl", "zxcvbnm"]
        key_h, gap = self.px(130), self.px(20)
        top = self.h - self.px(40) - 4 * (key_h + gap)
        self.draw.rectangle((0, top, self.w, self.h), fill=self.t["kbd"])
        key_w = (self.w - gap * 11) / 10
        font = self.font(54)
        for r, letters in enumerate(rows):
            y = top + gap + r * (key_h + gap)
            offset = (self.w - len(letters) * key_w - (len(letters) - 1) * gap) / 2
            for i, letter in enumerate(letters):
                x = offset + i * (key_w + gap)
                self.draw.rounded_rectangle((x, y, x + key_w, y + key_h), radius=self.px(12), fill=self.t["key"])
                self.draw.text((x + key_w / 2, y + key_h / 2), letter, font=font, fill=self.t["fg"], anchor="mm")
        y = top + gap + 3 * (key_h + gap)
        self.draw.rounded_rectangle(
            (self.w * 0.25, y, self.w * 0.75, y + key_h), radius=self.px(12), fill=self.t["key"]
        )
        self.out.keyboard = Box(0, top, self.w, self.h)
        return top

    def finish(self) -> Painted:
        self.out.image = np.asarray(self.img).copy()
        return self.out


def contacts_screen(width=1080, height=2340, theme="light", seed=0, rows=6, keyboard=False) -> Painted:
    """A messaging app: status bar, app bar, a contact list, a text field, buttons and a switch."""
    p = Painter(width, height, theme, seed)
    y = p.status_bar()
    y = p.app_bar(y, "Contacts")
    y = p.contact_list(y + p.px(24), rows)
    y = p.switch_row(y + p.px(64), "Show online only")
    y = p.edit_text(y + p.px(36), "Type a message")
    y += p.px(60)
    p.button(p.px(48), y, "Cancel", filled=False)
    p.button(p.w - p.px(48 + 360), y, "Send")
    if keyboard:
        top = p.keyboard()
        p.out.truth = [t for t in p.out.truth if t.box.y1 <= top]
        p.out.list_items = [b for b in p.out.list_items if b.y1 <= top]
    return p.finish()


def icon_grid_screen(columns=12, rows=24, width=1080, height=2340, theme="light", seed=0) -> Painted:
    """Hundreds of icons in a regular grid, each with a short number under it."""
    p = Painter(width, height, theme, seed)
    names = sorted(GLYPHS)
    cell_w, cell_h = width / columns, (height - p.px(120)) / rows
    for r in range(rows):
        for c in range(columns):
            cx, top = (c + 0.5) * cell_w, p.px(100) + r * cell_h
            p.icon(cx, top + cell_h * 0.35, names[(r * columns + c) % len(names)], size=44)
            label = str(r * columns + c + 1)
            font = p.font(24)
            p.draw.text((cx, top + cell_h * 0.8), label, font=font, fill=p.t["dim"], anchor="mm")
    return p.finish()
