"""A varied training screen: one of RECIPES (a launcher home screen, settings, a feed with ads, a
picture grid, an article, a chat, a form, a screenshot shown inside a screen, an interstitial ad),
Android or iOS chrome, light or dark, dense or sparse, at a real phone's size. Returns the pixels and
the ground truth as (detector class, Box) pairs in screen pixels.

    pixels, labels = varied_screen(random.Random(0), (1080, 2340))
"""

from __future__ import annotations

import random

import numpy as np

from ....geometry import Box
from . import ads, bars, content, nested
from .launcher import home_screen
from .sheet import Sheet
from .words import label

RECIPES = ("home", "settings", "feed", "grid", "article", "chat", "form", "recents", "share", "interstitial")
WEIGHTS = (4, 2, 3, 2, 1, 1, 1, 0.5, 0.5, 1)
SIZES = ((1080, 2340), (1080, 1920), (720, 1280), (1170, 2532), (1284, 2778), (1440, 3120), (750, 1334), (1536, 2048))


def _chips(sheet: Sheet, top: float) -> float:
    """A row of filter chips (TextButtons)."""
    p, rng = sheet.palette, sheet.rng
    x, h = sheet.dp(12), sheet.dp(32)
    for _ in range(rng.randint(3, 6)):
        text = label(rng)
        w = sheet.font(14).getlength(text) + sheet.dp(28)
        if x + w > sheet.width:
            break
        box = Box(x, top, x + w, top + h)
        selected = rng.random() < 0.25
        sheet.rect(
            box, p.accent if selected else None, h / 2, None if selected else p.muted, max(1, round(sheet.dp(1)))
        )
        sheet.text(
            box.center.x,
            box.center.y,
            text,
            14,
            p.on_accent if selected else p.text,
            anchor="mm",
            cls=None,
            script="latin",
        )
        sheet.label("TextButton", box)
        x += w + sheet.dp(8)
    return top + h + sheet.dp(8)


def _app_screen(sheet: Sheet, recipe: str) -> None:
    rng = sheet.rng
    ios = rng.random() < 0.4
    top = bars.status_bar(sheet, ios)
    bottom = sheet.height if ios and rng.random() < 0.3 else bars.navigation_bar(sheet, ios)
    if rng.random() < 0.6 and recipe not in ("chat", "form"):
        bottom = bars.bottom_tabs(sheet, bottom, ios)
    top = bars.top_bar(sheet, top, large=ios and recipe in ("settings", "feed", "grid") and rng.random() < 0.6)
    if recipe == "settings":
        content.settings_list(sheet, top, bottom, ios)
    elif recipe in ("feed", "interstitial"):
        if rng.random() < 0.4:
            top = ads.carousel(sheet, top + sheet.dp(8), bottom)
        content.feed(sheet, top, bottom, ad=ads.banner)
        if recipe == "interstitial":
            ads.interstitial(sheet)
    elif recipe == "grid":
        if rng.random() < 0.5:
            top = _chips(sheet, top + sheet.dp(8))
        content.picture_grid(sheet, top, bottom)
    elif recipe == "article":
        content.article(sheet, top, bottom)
        if rng.random() < 0.4:
            ads.banner(sheet, bottom - sheet.dp(64), bottom)
    elif recipe == "chat":
        content.chat(sheet, top, bottom)
    elif recipe == "form":
        content.form(sheet, top, bottom)
    elif recipe == "share":
        inner_rng = random.Random(rng.randrange(1 << 30))
        y = nested.screenshot_card(
            sheet,
            top + sheet.dp(16),
            bottom - sheet.dp(120),
            lambda w, h: varied_screen(inner_rng, (w, h), inner=True)[0],
        )
        content.settings_list(sheet, y + sheet.dp(8), bottom, ios)


def varied_screen(
    rng: random.Random,
    size: tuple[int, int] | None = None,
    dark: bool | None = None,
    recipe: str | None = None,
    inner: bool = False,
):
    """(pixels (height, width, 3) uint8, [(class, Box)]) for one varied screen."""
    width, height = size or rng.choice(SIZES)
    dark = rng.random() < 0.35 if dark is None else dark
    recipes = [r for r in RECIPES if not inner or r not in ("recents", "share")]
    recipe = recipe or rng.choices(recipes, [w for r, w in zip(RECIPES, WEIGHTS) if r in recipes])[0]
    density = rng.choice((0.8, 0.9, 1.0, 1.0, 1.1, 1.25))
    sheet = Sheet(width, height, rng, dark, density)
    if recipe == "home":
        home_screen(sheet)
    elif recipe == "recents":
        inner_rng = random.Random(rng.randrange(1 << 30))
        nested.recents(sheet, lambda w, h: varied_screen(inner_rng, (w, h), dark, inner=True)[0])
    else:
        _app_screen(sheet, recipe)
    return np.asarray(sheet.image, np.uint8).copy(), list(sheet.labels)
