"""Ads and banners of varied training screens: an in-feed banner (picture, headline, an "Ad" badge, a
call-to-action button), a promo carousel with page dots and an interstitial with a close button."""

from __future__ import annotations

from ....geometry import Box
from .controls import button, page_dots
from .sheet import Sheet
from .words import sentence

CALLS = ("Install", "Open", "Shop now", "Learn more", "Get", "Download", "Sign up", "Play now", "Order")


def banner(sheet: Sheet, top: float, bottom: float) -> float:
    p, rng = sheet.palette, sheet.rng
    h = sheet.dp(rng.choice((50, 64, 90, 100)))
    if top + h > bottom:
        return bottom
    box = Box(
        0 if rng.random() < 0.5 else sheet.dp(12),
        top,
        sheet.width - (0 if rng.random() < 0.5 else sheet.dp(12)),
        top + h,
    )
    sheet.rect(box, rng.choice((p.surface, (250, 250, 245), (30, 30, 40), p.divider)))
    ink = (240, 240, 240) if sum(sheet.image.getpixel((round(box.x0) + 2, round(box.y0) + 2))) < 300 else (30, 30, 30)
    pad = sheet.dp(8)
    s = h - 2 * pad
    sheet.picture(
        Box(box.x0 + pad, box.y0 + pad, box.x0 + pad + s, box.y1 - pad),
        rng.choice(("logo", "product", "art")),
        radius=sheet.dp(6),
    )
    x = box.x0 + 2 * pad + s
    sheet.text(x, box.y0 + pad, "Ad", 10, (255, 255, 255) if rng.random() < 0.5 else ink, bold=True, script="latin")
    sheet.text(
        x + sheet.dp(24),
        box.y0 + pad,
        sentence(rng, rng.randint(2, 5)),
        14,
        ink,
        bold=True,
        max_width=box.width - s - sheet.dp(150),
    )
    if h > sheet.dp(60):
        sheet.text(
            x,
            box.y0 + pad + sheet.dp(22),
            sentence(rng, rng.randint(3, 7)),
            12,
            ink,
            max_width=box.width - s - sheet.dp(130),
        )
    bw = sheet.dp(92)
    button(
        sheet,
        Box(box.x1 - pad - bw, box.center.y - sheet.dp(16), box.x1 - pad, box.center.y + sheet.dp(16)),
        rng.choice(CALLS),
        "filled",
    )
    if rng.random() < 0.5:
        sheet.icon(box.x1 - sheet.dp(8), box.y0 + sheet.dp(8), 12, ink, "close")
    return box.y1


def carousel(sheet: Sheet, top: float, bottom: float) -> float:
    rng = sheet.rng
    h = min(bottom - top, sheet.dp(rng.uniform(140, 220)))
    margin = sheet.dp(rng.choice((0, 12, 16)))
    box = Box(margin, top, sheet.width - margin, top + h)
    sheet.picture(box, rng.choice(("photo", "art", "food", "product")), radius=sheet.dp(rng.choice((0, 12, 16))))
    if rng.random() < 0.7:
        sheet.text(
            box.x0 + sheet.dp(16),
            box.y1 - sheet.dp(56),
            sentence(rng, rng.randint(2, 5), sheet.script),
            22,
            (255, 255, 255),
            bold=True,
            max_width=box.width * 0.8,
        )
    if rng.random() < 0.5:
        button(
            sheet,
            Box(
                box.x0 + sheet.dp(16), box.y1 - sheet.dp(30) - sheet.dp(8), box.x0 + sheet.dp(126), box.y1 - sheet.dp(8)
            ),
            rng.choice(CALLS),
            "filled",
        )
    page_dots(sheet, sheet.width / 2, box.y1 + sheet.dp(12))
    return box.y1 + sheet.dp(24)


def interstitial(sheet: Sheet) -> None:
    """A full-screen ad over a dimmed page: a picture, a headline, a button and a small close icon."""
    rng = sheet.rng
    dim = sheet.image.point(lambda v: int(v * 0.45))
    sheet.image.paste(dim)
    margin = sheet.dp(rng.choice((0, 24, 32)))
    top = sheet.dp(rng.uniform(60, 140)) if margin else 0
    box = Box(margin, top, sheet.width - margin, sheet.height - top)
    # what the ad covers is gone; what shows dimmed round it is still labelled, as on real screens
    sheet.labels[:] = [(cls, b) for cls, b in sheet.labels if b.intersection(box) <= 0]
    sheet.rect(box, (255, 255, 255) if rng.random() < 0.6 else (25, 25, 30), sheet.dp(16) if margin else 0)
    ink = (20, 20, 20) if sum(sheet.image.getpixel((round(box.center.x), round(box.y0) + 4))) > 500 else (240, 240, 240)
    pic = Box(
        box.x0 + sheet.dp(16),
        box.y0 + sheet.dp(48),
        box.x1 - sheet.dp(16),
        box.y0 + sheet.dp(48) + min(box.width * 0.8, box.height * 0.45),
    )
    sheet.picture(pic, rng.choice(("product", "food", "art", "photo")), radius=sheet.dp(12))
    sheet.text(
        box.center.x,
        pic.y1 + sheet.dp(24),
        sentence(rng, rng.randint(2, 5)),
        22,
        ink,
        bold=True,
        anchor="ma",
        max_width=box.width * 0.9,
    )
    sheet.paragraph(
        box.x0 + sheet.dp(24), pic.y1 + sheet.dp(64), box.width - sheet.dp(48), sentence(rng, 18), 14, 2, ink
    )
    by = min(box.y1 - sheet.dp(64), pic.y1 + sheet.dp(130))
    button(sheet, Box(box.x0 + sheet.dp(24), by, box.x1 - sheet.dp(24), by + sheet.dp(48)), rng.choice(CALLS), "filled")
    sheet.icon(box.x1 - sheet.dp(22), box.y0 + sheet.dp(22), rng.choice((16, 20, 24)), ink, "close")
