"""Screenshots inside screens: another varied screen, shrunk, shown as one picture (a recent-apps
card, a share preview, a tutorial's phone). What the inner screen holds is not labelled: to the
detector it is one Image."""

from __future__ import annotations

from PIL import Image, ImageDraw

from ....geometry import Box
from .controls import button
from .sheet import Sheet
from .words import label


def screenshot_card(sheet: Sheet, top: float, bottom: float, inner, ink=None) -> float:
    """Pastes `inner(width, height)`'s pixels (an ndarray) into a card with a caption; returns its bottom."""
    rng = sheet.rng
    scale = rng.uniform(0.35, 0.7)
    w, h = round(sheet.width * scale), round(sheet.height * scale)
    if top + h + sheet.dp(40) > bottom:
        h = round(bottom - top - sheet.dp(40))
        w = round(h * sheet.width / sheet.height)
    if w < sheet.dp(60) or h < sheet.dp(60):
        return top
    pixels = inner(w, h)
    x = round((sheet.width - w) / 2)
    radius = sheet.dp(rng.choice((0, 12, 20)))
    mask = Image.new("L", (w, h), 0)
    ImageDraw.Draw(mask).rounded_rectangle((0, 0, w - 1, h - 1), radius=radius, fill=255)
    sheet.rect(Box(x - 2, top - 2, x + w + 2, top + h + 2), sheet.palette.divider, radius)
    sheet.image.paste(Image.fromarray(pixels, "RGB"), (x, round(top)), mask)
    sheet.label("Image", Box(x, top, x + w, top + h))
    y = top + h + sheet.dp(10)
    sheet.text(
        sheet.width / 2,
        y,
        label(rng, sheet.script),
        14,
        ink or sheet.palette.text,
        anchor="ma",
        max_width=sheet.width * 0.8,
    )
    return y + sheet.dp(26)


def recents(sheet: Sheet, inner) -> None:
    """Android's recent apps: one large screenshot card between its neighbours' edges, buttons under it."""
    dark = sheet.rng.random() < 0.7
    sheet.image.paste((40, 40, 45) if dark else (225, 225, 230), (0, 0, sheet.width, sheet.height))
    top = sheet.height * 0.12
    y = screenshot_card(sheet, top, sheet.height * 0.85, inner, (235, 235, 235) if dark else (30, 30, 30))
    if y > top:
        for i, text in enumerate(("Screenshot", "Select")):
            cx = sheet.width * (0.35 + 0.3 * i)
            button(sheet, Box(cx - sheet.dp(60), y + sheet.dp(8), cx + sheet.dp(60), y + sheet.dp(44)), text, "tonal")
