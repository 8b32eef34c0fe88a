"""Text drawn with a system font onto a plain page: the picture, and for each line its ink box and
the looser box a text detector gives (grown by `loose` of the line's height above and below)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from periguru.elements import Element
from periguru.geometry import Box

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"


@dataclass
class Page:
    width: int = 1080
    height: int = 900
    background: tuple = (250, 250, 250)
    image: Image.Image = field(init=False)
    lines: list[tuple[str, Box]] = field(default_factory=list)

    def __post_init__(self):
        self.image = Image.new("RGB", (self.width, self.height), self.background)

    def font(self, size: int) -> ImageFont.FreeTypeFont:
        return ImageFont.truetype(FONT, size)

    def text(self, x: float, y: float, text: str, size: int = 40, colour=(30, 30, 30)) -> Box:
        """Draw one line with its top-left at (x, y); its ink box."""
        draw = ImageDraw.Draw(self.image)
        draw.text((x, y), text, font=self.font(size), fill=colour)
        x0, y0, x1, y1 = draw.textbbox((x, y), text, font=self.font(size))
        box = Box(float(x0), float(y0), float(x1), float(y1))
        self.lines.append((text, box))
        return box

    def wrapped(self, x: float, y: float, text: str, width: float, size: int = 40, leading: float = 1.4) -> list[Box]:
        """A paragraph broken greedily where the next word would pass `width`."""
        font, rows, row = self.font(size), [], ""
        for word in text.split():
            trial = f"{row} {word}".strip()
            if row and font.getlength(trial) > width:
                rows.append(row)
                row = word
            else:
                row = trial
        rows.append(row)
        return [self.text(x, y + k * leading * size, r, size) for k, r in enumerate(rows)]

    def block(self, box: Box, colour) -> None:
        ImageDraw.Draw(self.image).rectangle(box.to_list(), fill=colour)

    def array(self) -> np.ndarray:
        return np.asarray(self.image).copy()

    def detector_words(self, loose: float = 0.6) -> list[Element]:
        """Each line as a text detector reports it: its box grown above and below."""
        return [
            Element(0, "Text", Box(b.x0 - 4, b.y0 - loose * b.height, b.x1 + 4, b.y1 + loose * b.height), t)
            for t, b in self.lines
        ]
