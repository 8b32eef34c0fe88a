"""A launcher home screen: a wallpaper, a clock or weather widget, perhaps a search pill, a grid of
colourful app icons with their names under them (Icon + Text), page dots and a dock without names."""

from __future__ import annotations

from ....geometry import Box
from ...render.app_icons import app_icon
from ...render.wallpapers import wallpaper
from . import bars
from .controls import page_dots, text_field
from .sheet import Sheet
from .words import label

WEEKDAYS = ("Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday", "Sunday")
MONTHS = ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec")


def _clock_widget(sheet: Sheet, top: float, ink) -> float:
    rng = sheet.rng
    big = rng.choice((56, 64, 80))
    centred = rng.random() < 0.6
    x, anchor = (sheet.width / 2, "ma") if centred else (sheet.dp(24), "la")
    clock = f"{rng.randint(1, 12)}:{rng.randint(0, 59):02d}"
    drawn = sheet.text(x, top, clock, big, ink, bold=rng.random() < 0.4, anchor=anchor, script="latin")
    y = (drawn.y1 if drawn else top + sheet.dp(big)) + sheet.dp(4)
    date = f"{rng.choice(WEEKDAYS)}, {rng.choice(MONTHS)} {rng.randint(1, 28)}"
    drawn = sheet.text(x, y, date, 16, ink, anchor=anchor, script="latin")
    return (drawn.y1 if drawn else y + sheet.dp(20)) + sheet.dp(16)


def _weather_widget(sheet: Sheet, top: float) -> float:
    rng = sheet.rng
    p = sheet.palette
    w = sheet.width - sheet.dp(32) if rng.random() < 0.5 else sheet.width / 2 - sheet.dp(24)
    box = Box(sheet.dp(16), top, sheet.dp(16) + w, top + sheet.dp(rng.choice((96, 120, 150))))
    tint = p.accent if rng.random() < 0.6 else (255, 255, 255)
    sheet.rect(box, tint, sheet.dp(rng.choice((16, 22, 28))))
    ink = (255, 255, 255) if sum(tint) < 560 else (30, 30, 30)
    sheet.text(
        box.x0 + sheet.dp(16),
        box.y0 + sheet.dp(12),
        rng.choice(("Berlin", "Tokyo", "Lisbon", "Austin", "Cairo")),
        14,
        ink,
        bold=True,
        script="latin",
    )
    sheet.text(box.x0 + sheet.dp(16), box.y0 + sheet.dp(34), f"{rng.randint(-5, 35)}°", 34, ink, script="latin")
    sheet.icon(
        box.x1 - sheet.dp(34),
        box.y0 + sheet.dp(34),
        32,
        ink,
        rng.choice(("wb_sunny", "cloud", "ac_unit", "thunderstorm", "water_drop")),
    )
    if box.height > sheet.dp(110):
        sheet.text(
            box.x0 + sheet.dp(16),
            box.y1 - sheet.dp(28),
            rng.choice(("Sunny", "Cloudy", "Light rain", "Clear")),
            13,
            ink,
            script="latin",
        )
    return box.y1 + sheet.dp(16)


def home_screen(sheet: Sheet) -> None:
    rng = sheet.rng
    ios = rng.random() < 0.4
    sheet.set_background(wallpaper(sheet.np_rng, sheet.width, sheet.height, dark=sheet.dark or rng.random() < 0.4))
    ink = (255, 255, 255) if rng.random() < 0.8 else (20, 20, 20)
    top = bars.status_bar(sheet, ios, ink) + sheet.dp(12)
    widget = rng.random()
    if widget < 0.4:
        top = _clock_widget(sheet, top, ink)
    elif widget < 0.7:
        top = _weather_widget(sheet, top)
    if not ios and rng.random() < 0.5:
        top = (
            text_field(sheet, Box(sheet.dp(16), top, sheet.width - sheet.dp(16), top + sheet.dp(48)), search=True)
            or Box(0, top, 1, top + sheet.dp(48))
        ).y1 + sheet.dp(16)

    columns = rng.choice((4, 4, 5, 6) if not ios else (4, 4, 5))
    size = sheet.width / columns * rng.uniform(0.5, 0.68)
    shape = rng.choice(("rounded", "squircle", "circle", None))
    cell_w = sheet.width / columns
    cell_h = size + sheet.dp(rng.uniform(30, 44))
    dock_h = size + sheet.dp(36)
    bottom = sheet.height - dock_h - sheet.dp(40)
    rows = max(1, min(rng.randint(2, 7), int((bottom - top) // cell_h)))
    names = rng.random() < 0.93
    for row in range(rows):
        for col in range(columns):
            if rng.random() < 0.08:
                continue
            cx = cell_w * (col + 0.5)
            y = top + row * cell_h
            box = sheet.paste(app_icon(sheet.np_rng, size, shape), cx - size / 2, y)
            sheet.label("Icon", box)
            if names:
                sheet.text(
                    cx, box.y1 + sheet.dp(5), label(rng, sheet.script), 12, ink, anchor="ma", max_width=cell_w * 0.95
                )
    dots_y = sheet.height - dock_h - sheet.dp(24)
    if rng.random() < 0.7:
        page_dots(sheet, sheet.width / 2, dots_y, on_dark=ink == (255, 255, 255))
    dock = Box(
        sheet.dp(12), sheet.height - dock_h - sheet.dp(8), sheet.width - sheet.dp(12), sheet.height - sheet.dp(8)
    )
    if rng.random() < 0.5:
        sheet.rect(dock, (255, 255, 255) if rng.random() < 0.5 else (40, 40, 40), sheet.dp(28))
    count = min(columns, rng.randint(4, 5))
    for i in range(count):
        cx = dock.x0 + dock.width * (i + 0.5) / count
        box = sheet.paste(app_icon(sheet.np_rng, size, shape), cx - size / 2, dock.center.y - size / 2)
        sheet.label("Icon", box)
