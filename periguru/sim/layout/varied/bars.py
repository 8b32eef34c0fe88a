"""System and app bars of varied training screens: Android and iOS status bars, a top app bar, a bottom
navigation or iOS tab bar, and Android's navigation bar (three buttons or a gesture handle). Each
returns where it ends (the top bars) or begins (the bottom bars)."""

from __future__ import annotations

from ....geometry import Box
from .sheet import Sheet
from .words import label


def status_bar(sheet: Sheet, ios: bool, color=None) -> float:
    """Time at the left (iOS: bold, centred in its half), signal, wifi and battery at the right."""
    height = sheet.dp(44 if ios else 24)
    color = color or sheet.palette.text
    cy = height / 2 + (sheet.dp(3) if ios else 0)
    clock = f"{sheet.rng.randint(1, 12)}:{sheet.rng.randint(0, 59):02d}"
    if ios:
        sheet.text(sheet.dp(46), cy, clock, 15, color, bold=True, anchor="mm", script="latin")
        if sheet.rng.random() < 0.5:  # the notch or island
            w = sheet.dp(sheet.rng.choice((120, 160)))
            sheet.rect(
                Box(sheet.width / 2 - w / 2, sheet.dp(6), sheet.width / 2 + w / 2, sheet.dp(36)),
                (0, 0, 0),
                sheet.dp(16),
            )
        x = sheet.width - sheet.dp(30)
        sheet.rect(
            Box(x - sheet.dp(12), cy - sheet.dp(6), x + sheet.dp(12), cy + sheet.dp(6)), None, sheet.dp(3), color, 2
        )
        sheet.rect(Box(x - sheet.dp(10), cy - sheet.dp(4), x + sheet.dp(5), cy + sheet.dp(4)), color, sheet.dp(1))
        sheet.label("Icon", Box(x - sheet.dp(12), cy - sheet.dp(6), x + sheet.dp(13), cy + sheet.dp(6)))
        for i, name in enumerate(("wifi", "signal_cellular_alt")):
            sheet.icon(x - sheet.dp(30 + 22 * i), cy, 16, color, name)
    else:
        sheet.text(sheet.dp(16), cy, clock, 13, color, anchor="lm", script="latin")
        for i in range(sheet.rng.randint(0, 3)):
            sheet.icon(
                sheet.dp(56 + 18 * i), cy, 14, color, sheet.rng.choice(("notifications", "mail", "chat", "place"))
            )
        for i, name in enumerate(("battery_full", "signal_cellular_alt", "wifi")):
            sheet.icon(sheet.width - sheet.dp(18 + 18 * i), cy, 15, color, name)
    return height


def top_bar(sheet: Sheet, top: float, title: str | None = None, large: bool = False) -> float:
    """A title with a navigation icon and one to three actions; iOS-style large titles sit below."""
    p = sheet.palette
    height = sheet.dp(56)
    filled = sheet.rng.random() < 0.35
    if filled:
        sheet.rect(Box(0, top, sheet.width, top + height), p.accent)
    ink = p.on_accent if filled else p.text
    cy = top + height / 2
    if sheet.rng.random() < 0.8:
        sheet.icon(sheet.dp(28), cy, 24, ink, sheet.rng.choice(("menu", "arrow_back", "close", "chevron_left")))
    title = title or label(sheet.rng, sheet.script)
    if not large:
        sheet.text(
            sheet.dp(72), cy, title, 20, ink, bold=sheet.rng.random() < 0.5, anchor="lm", max_width=sheet.width * 0.5
        )
    for i in range(sheet.rng.randint(1, 3)):
        sheet.icon(sheet.width - sheet.dp(28 + 44 * i), cy, 24, ink)
    if large:
        sheet.text(sheet.dp(16), top + height + sheet.dp(4), title, 32, p.text, bold=True, max_width=sheet.width * 0.9)
        return top + height + sheet.dp(48)
    return top + height


def bottom_tabs(sheet: Sheet, bottom: float, ios: bool) -> float:
    """Three to five tabs, each an icon over a label (iOS: small labels on a translucent bar)."""
    p = sheet.palette
    height = sheet.dp(50 if ios else 64)
    top = bottom - height
    sheet.rect(Box(0, top, sheet.width, bottom), p.surface)
    sheet.draw.line((0, top, sheet.width, top), fill=p.divider, width=max(1, round(sheet.dp(0.5))))
    count = sheet.rng.randint(3, 5)
    chosen = sheet.rng.randrange(count)
    labels_only = not ios and sheet.rng.random() < 0.15
    for i in range(count):
        cx = sheet.width * (i + 0.5) / count
        ink = p.accent if i == chosen else p.muted
        if not labels_only:
            sheet.icon(cx, top + height * 0.38, 24 if not ios else 26, ink)
        if labels_only or sheet.rng.random() < 0.85:
            y = top + height * (0.8 if not labels_only else 0.5)
            sheet.text(
                cx,
                y,
                label(sheet.rng),
                10 if ios else 12,
                ink,
                anchor="mm",
                max_width=sheet.width / count * 0.9,
                script="latin",
            )
    return top


def navigation_bar(sheet: Sheet, ios: bool) -> float:
    """Android's back / home / recents (or a gesture handle); iOS's home indicator. Returns its top."""
    p = sheet.palette
    if ios or sheet.rng.random() < 0.5:
        height = sheet.dp(34 if ios else 20)
        top = sheet.height - height
        w = sheet.dp(134 if ios else 108)
        y = sheet.height - height / 2
        sheet.rect(
            Box(sheet.width / 2 - w / 2, y - sheet.dp(2.5), sheet.width / 2 + w / 2, y + sheet.dp(2.5)),
            p.text,
            sheet.dp(3),
        )
        return top
    height = sheet.dp(48)
    top = sheet.height - height
    sheet.rect(Box(0, top, sheet.width, sheet.height), (0, 0, 0) if sheet.rng.random() < 0.5 else p.surface)
    ink = (230, 230, 230) if sum(sheet.image.getpixel((2, round(top) + 2))) < 300 else (60, 60, 60)
    for i, name in enumerate(("arrow_back_ios", "radio_button_unchecked", "crop_square")):
        sheet.icon(sheet.width * (0.25 + 0.25 * i), top + height / 2, 22, ink, name)
    return top
