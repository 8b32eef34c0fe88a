"""Turns a layout's draw operations into pixels. Everything that does not change between frames is
cached: text and icon masks, rounded-corner masks, generated images."""

from __future__ import annotations

from collections import OrderedDict

import numpy as np
from PIL import Image, ImageDraw

from ...geometry import Box
from . import fonts, images
from .canvas import IconOp, ImageOp, Rect, ShapeOp, TextOp
from .icons import icon_char

SUPERSAMPLE = 3


class _Cache:
    """A small LRU cache bounded by an approximate byte budget."""

    def __init__(self, budget_bytes: int):
        self.budget, self.used = budget_bytes, 0
        self.items: OrderedDict = OrderedDict()
        self.sizes: dict = {}

    def get(self, key):
        value = self.items.get(key)
        if value is not None:
            self.items.move_to_end(key)
        return value

    def put(self, key, value, size: int):
        if key in self.items:
            self.used -= self.sizes.get(key, 0)
        self.items[key] = value
        self.sizes[key] = size
        self.used += size
        while self.used > self.budget and len(self.items) > 1:
            old, _ = self.items.popitem(last=False)
            self.used -= self.sizes.pop(old, 0)
        return value


def _ibox(box: Box) -> tuple[int, int, int, int]:
    return round(box.x0), round(box.y0), round(box.x1), round(box.y1)


def _intersect(a: tuple, b: tuple) -> tuple | None:
    x0, y0, x1, y1 = max(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), min(a[3], b[3])
    return (x0, y0, x1, y1) if x1 > x0 and y1 > y0 else None


class Painter:
    def __init__(self, seed: int = 0):
        self.seed = seed
        self.masks = _Cache(96 << 20)
        self.pictures = _Cache(160 << 20)

    def paint(self, ops: list, width: int, height: int) -> np.ndarray:
        frame = Image.new("RGB", (width, height), (255, 255, 255))
        screen = (0, 0, width, height)
        draw = ImageDraw.Draw(frame)
        for op in ops:
            clip = screen if op.clip is None else (_intersect(_ibox(op.clip), screen) or (0, 0, 0, 0))
            if clip[2] <= clip[0] or clip[3] <= clip[1]:
                continue
            if isinstance(op, Rect):
                self._rect(frame, op, clip)
            elif isinstance(op, TextOp):
                self._text(frame, op, clip)
            elif isinstance(op, IconOp):
                self._icon(frame, op, clip)
            elif isinstance(op, ImageOp):
                self._image(frame, op, clip)
            elif isinstance(op, ShapeOp):
                self._shape(draw, op)
        return np.array(frame)

    # ---------------------------------------------------------------- pasting with a clip
    @staticmethod
    def _paste(
        frame: Image.Image, source, at: tuple[int, int], mask: Image.Image | None, clip: tuple, size: tuple[int, int]
    ) -> None:
        x, y = at
        region = _intersect((x, y, x + size[0], y + size[1]), clip)
        if region is None:
            return
        crop = (region[0] - x, region[1] - y, region[2] - x, region[3] - y)
        full = crop == (0, 0, size[0], size[1])
        m = mask if (mask is None or full) else mask.crop(crop)
        if isinstance(source, Image.Image):
            s = source if full else source.crop(crop)
            frame.paste(s, region[:2], m)
        else:
            frame.paste(source, region, m)

    # ---------------------------------------------------------------- shapes
    def _round_mask(self, w: int, h: int, r: float, corners: tuple, inset: float = 0.0) -> Image.Image:
        key = ("round", w, h, round(r, 1), corners, round(inset, 1))
        mask = self.masks.get(key)
        if mask is not None:
            return mask
        s = SUPERSAMPLE
        big = Image.new("L", (w * s, h * s), 0)
        d = ImageDraw.Draw(big)
        r = max(0.0, min(r, w / 2, h / 2))
        d.rounded_rectangle(
            (inset * s, inset * s, w * s - 1 - inset * s, h * s - 1 - inset * s),
            radius=max(0, (r - inset) * s),
            fill=255,
            corners=corners,
        )
        mask = big.resize((w, h), Image.BOX)
        return self.masks.put(key, mask, w * h)

    def _alpha_mask(self, w: int, h: int, alpha: float) -> Image.Image:
        key = ("alpha", w, h, round(alpha, 3))
        mask = self.masks.get(key)
        if mask is None:
            mask = self.masks.put(key, Image.new("L", (w, h), round(255 * alpha)), w * h)
        return mask

    def _rect(self, frame, op: Rect, clip) -> None:
        x0, y0, x1, y1 = _ibox(op.box)
        w, h = x1 - x0, y1 - y0
        if w <= 0 or h <= 0:
            return
        if op.radius <= 0.5 and op.alpha >= 1.0 and not op.outline_width:
            region = _intersect((x0, y0, x1, y1), clip)
            if region:
                frame.paste(op.color, region)
            return
        if op.radius <= 0.5:
            mask = self._alpha_mask(w, h, op.alpha) if op.alpha < 1.0 else None
        else:
            mask = self._round_mask(w, h, op.radius, op.corners)
            if op.alpha < 1.0:
                key = ("round-alpha", w, h, round(op.radius, 1), op.corners, round(op.alpha, 3))
                faded = self.masks.get(key)
                if faded is None:
                    faded = self.masks.put(key, mask.point(lambda v: round(v * op.alpha)), w * h)
                mask = faded
        if op.outline_width and op.outline is not None:
            outer = mask if mask is not None else self._round_mask(w, h, 0, op.corners)
            self._paste(frame, op.outline, (x0, y0), outer, clip, (w, h))
            inner = self._round_mask(w, h, op.radius, op.corners, inset=op.outline_width)
            self._paste(frame, op.color, (x0, y0), inner, clip, (w, h))
            return
        self._paste(frame, op.color, (x0, y0), mask, clip, (w, h))

    def _shape(self, draw: ImageDraw.ImageDraw, op: ShapeOp) -> None:
        width = max(1, round(op.width)) if op.width else 0
        if op.kind == "polygon":
            if width:
                draw.line(list(op.points) + [op.points[0]], fill=op.color, width=width, joint="curve")
            else:
                draw.polygon(op.points, fill=op.color)
        elif op.kind == "ellipse":
            draw.ellipse(op.points, outline=op.color if width else None, fill=None if width else op.color, width=width)
        elif op.kind == "rectangle":
            draw.rounded_rectangle(
                op.points,
                radius=max(1, width),
                outline=op.color if width else None,
                fill=None if width else op.color,
                width=width,
            )

    # ---------------------------------------------------------------- text and icons
    def _text(self, frame, op: TextOp, clip) -> None:
        if not op.lines:
            return
        w = int(op.width + 0.999) + 4
        h = int(op.line_height * len(op.lines) + 0.999) + 2
        key = ("text", op.lines, op.family, op.weight, op.size, round(op.line_height, 2), w, op.align)
        mask = self.masks.get(key)
        if mask is None:
            mask = Image.new("L", (w, h), 0)
            d = ImageDraw.Draw(mask)
            f = fonts.font(op.family, op.weight, op.size)
            for i, line in enumerate(op.lines):
                y = op.line_height * i + op.line_height / 2
                pieces = fonts.runs(op.family, op.weight, line)
                if len(pieces) > 1 or pieces[0][0]:
                    self._mixed_line(d, op, pieces, f, w, y)
                elif op.align == "center":
                    d.text(((w - 4) / 2, y), line, font=f, fill=255, anchor="mm")
                elif op.align == "right":
                    d.text((w - 4, y), line, font=f, fill=255, anchor="rm")
                else:
                    d.text((0, y), line, font=f, fill=255, anchor="lm")
            self.masks.put(key, mask, w * h)
        self._paste(frame, op.color, (round(op.x), round(op.y)), mask, clip, mask.size)

    @staticmethod
    def _mixed_line(d: ImageDraw.ImageDraw, op: TextOp, pieces, primary, w: int, y: float) -> None:
        """A line with characters from the fallback font: runs side by side on the primary font's baseline
        (where its "lm" anchor would put it)."""
        ascent, descent = primary.getmetrics()
        baseline = y + (ascent - descent) / 2
        total = fonts.text_width(op.family, op.weight, op.size, "".join(piece for _, piece in pieces))
        x = {"center": (w - 4 - total) / 2, "right": w - 4 - total}.get(op.align, 0.0)
        for fallback, piece in pieces:
            f = fonts.run_font(op.family, op.weight, op.size, fallback)
            d.text((x, baseline), piece, font=f, fill=255, anchor="ls")
            x += f.getlength(piece)

    def _icon(self, frame, op: IconOp, clip) -> None:
        x0, y0, x1, y1 = _ibox(op.box)
        s = max(4, min(x1 - x0, y1 - y0))
        key = ("icon", op.name, s)
        mask = self.masks.get(key)
        if mask is None:
            mask = Image.new("L", (s, s), 0)
            ImageDraw.Draw(mask).text(
                (s / 2, s / 2), icon_char(op.name), font=fonts.icon_font(s), fill=255, anchor="mm"
            )
            self.masks.put(key, mask, s * s)
        self._paste(frame, op.color, (x0, y0), mask, clip, (s, s))

    # ---------------------------------------------------------------- pictures
    def _image(self, frame, op: ImageOp, clip) -> None:
        x0, y0, x1, y1 = _ibox(op.box)
        w, h = x1 - x0, y1 - y0
        if w <= 0 or h <= 0 or not op.image:
            return
        key = (op.image, w, h)
        picture = self.pictures.get(key)
        if picture is None:
            picture = self.pictures.put(key, images.generate(op.image, w, h, self.seed), w * h * 3)
        if op.shape == "circle":
            mask = self._ellipse_mask(w, h)
        elif op.shape in ("rounded", "top_rounded") and op.radius > 0.5:
            corners = (True, True, False, False) if op.shape == "top_rounded" else (True, True, True, True)
            mask = self._round_mask(w, h, op.radius, corners)
        else:
            mask = None
        self._paste(frame, picture, (x0, y0), mask, clip, (w, h))

    def _ellipse_mask(self, w: int, h: int) -> Image.Image:
        key = ("ellipse", w, h)
        mask = self.masks.get(key)
        if mask is None:
            s = SUPERSAMPLE
            big = Image.new("L", (w * s, h * s), 0)
            ImageDraw.Draw(big).ellipse((0, 0, w * s - 1, h * s - 1), fill=255)
            mask = self.masks.put(key, big.resize((w, h), Image.BOX), w * h)
        return mask
