"""The bodies of varied app screens, dense or sparse: settings lists (iOS grouped or Android rows with
switches, chevrons, values), feeds of cards, picture grids, articles (in any installed script), chat
threads and forms. Each draws from `top` down to `bottom` and labels as the simulated apps do: rows
and cards are list items (Block), what they hold is labelled inside them."""

from __future__ import annotations

from ....geometry import Box
from ...render.app_icons import app_icon
from .controls import button, check_row, segmented, switch, text_field
from .sheet import Sheet
from .words import label, sentence


def settings_list(sheet: Sheet, top: float, bottom: float, ios: bool) -> None:
    p, rng = sheet.palette, sheet.rng
    margin = sheet.dp(16) if ios else 0
    y = top + sheet.dp(8)
    if rng.random() < 0.3:
        y = segmented(sheet, sheet.dp(16), sheet.width - sheet.dp(16), y) + sheet.dp(16)
    if rng.random() < 0.4:
        y = (
            text_field(sheet, Box(sheet.dp(16), y, sheet.width - sheet.dp(16), y + sheet.dp(36)), search=True)
            or Box(0, y, 1, y + sheet.dp(36))
        ).y1 + sheet.dp(16)
    row_h = sheet.dp(rng.choice((44, 48, 56, 64, 72)))
    icons = rng.random() < 0.7
    squares = ios or rng.random() < 0.3
    while y + row_h < bottom:
        group = rng.randint(2, 6)
        if ios:
            sheet.rect(Box(margin, y, sheet.width - margin, min(bottom, y + group * row_h)), p.surface, sheet.dp(10))
        for _ in range(group):
            if y + row_h > bottom:
                return
            cy = y + row_h / 2
            x = margin + sheet.dp(16)
            if icons and squares:
                size = sheet.dp(29)
                sheet.label("Icon", sheet.paste(app_icon(sheet.np_rng, size, "rounded"), x, cy - size / 2))
                x += size + sheet.dp(14)
            elif icons:
                sheet.icon(x + sheet.dp(12), cy, 24, p.muted)
                x += sheet.dp(48)
            two_lines = row_h >= sheet.dp(60) and rng.random() < 0.8
            trailing = rng.choice(("switch", "chevron", "value", "none"))
            room = sheet.width - margin - x - sheet.dp(90)
            if two_lines:
                sheet.text(x, cy - sheet.dp(2), label(rng, sheet.script), 16, p.text, anchor="ld", max_width=room)
                sheet.text(
                    x, cy + sheet.dp(2), sentence(rng, rng.randint(2, 6)), 13, p.muted, anchor="la", max_width=room
                )
            else:
                sheet.text(x, cy, label(rng, sheet.script), 16, p.text, anchor="lm", max_width=room)
            right = sheet.width - margin - sheet.dp(16)
            if trailing == "switch":
                switch(sheet, right, cy, ios)
            elif trailing == "chevron":
                sheet.icon(right - sheet.dp(8), cy, 20, p.muted, "chevron_right")
            elif trailing == "value":
                sheet.text(
                    right - sheet.dp(20),
                    cy,
                    rng.choice(("On", "Off", "Auto", "English", "2 GB", "None")),
                    15,
                    p.muted,
                    anchor="rm",
                )
                sheet.icon(right - sheet.dp(6), cy, 18, p.muted, "chevron_right")
            sheet.label("Block", Box(margin, y, sheet.width - margin, y + row_h))
            y += row_h
            sheet.draw.line((x, y, sheet.width - margin, y), fill=p.divider, width=1)
        y += sheet.dp(rng.choice((20, 28, 36)))
        if y + sheet.dp(24) < bottom and rng.random() < 0.6:
            sheet.text(
                margin + sheet.dp(16),
                y - sheet.dp(4),
                label(rng).upper() if ios else label(rng),
                12,
                p.muted if ios else p.accent,
                anchor="ld",
            )
            y += sheet.dp(6)


def feed(sheet: Sheet, top: float, bottom: float, ad=None) -> None:
    """Cards: a picture (full width or at the side), a title, a line or two, actions; an ad now and then."""
    p, rng = sheet.palette, sheet.rng
    margin = sheet.dp(rng.choice((0, 8, 12, 16)))
    y = top + sheet.dp(8)
    side = rng.random() < 0.4
    while y < bottom - sheet.dp(40):
        if ad is not None and rng.random() < 0.2:
            y = ad(sheet, y, bottom) + sheet.dp(12)
            continue
        x0, x1 = margin, sheet.width - margin
        card_top = y
        if margin and rng.random() < 0.7:
            height = sheet.dp(110) if side else sheet.dp(rng.uniform(230, 330))
            sheet.rect(Box(x0, y, x1, min(bottom, y + height)), p.surface, sheet.dp(rng.choice((4, 8, 12, 16))))
        pad = sheet.dp(12)
        if side:
            s = sheet.dp(84)
            sheet.picture(Box(x1 - pad - s, y + pad, x1 - pad, y + pad + s), radius=sheet.dp(rng.choice((0, 6, 12))))
            sheet.text(
                x0 + pad,
                y + pad,
                sentence(rng, rng.randint(2, 6), sheet.script),
                16,
                p.text,
                bold=True,
                max_width=x1 - x0 - s - 3 * pad,
            )
            sheet.paragraph(
                x0 + pad,
                y + pad + sheet.dp(26),
                x1 - x0 - s - 3 * pad,
                sentence(rng, 14),
                13,
                rng.randint(1, 3),
                p.muted,
            )
            y += s + 2 * pad
        else:
            h = sheet.dp(rng.uniform(140, 220))
            if rng.random() < 0.25:  # a header line with an avatar
                sheet.picture(
                    Box(x0 + pad, y + pad, x0 + pad + sheet.dp(36), y + pad + sheet.dp(36)), "avatar", circle=True
                )
                sheet.text(
                    x0 + pad + sheet.dp(46), y + pad + sheet.dp(18), label(rng), 14, p.text, bold=True, anchor="lm"
                )
                sheet.icon(x1 - pad - sheet.dp(12), y + pad + sheet.dp(18), 22, p.muted, "more_vert")
                y += sheet.dp(36) + 2 * pad
                if y > bottom - sheet.dp(24):  # the header filled the screen: no room for its picture
                    break
            sheet.picture(Box(x0, y, x1, min(bottom, y + h)), radius=0 if not margin else sheet.dp(8))
            y += h + pad
            if y > bottom - sheet.dp(24):
                break
            sheet.text(
                x0 + pad,
                y,
                sentence(rng, rng.randint(3, 8), sheet.script),
                17,
                p.text,
                bold=True,
                max_width=x1 - x0 - 2 * pad,
            )
            y += sheet.dp(26)
            if rng.random() < 0.6:
                sheet.paragraph(x0 + pad, y, x1 - x0 - 2 * pad, sentence(rng, 20), 14, 2, p.muted)
                y += sheet.dp(40)
            if rng.random() < 0.6:
                for i in range(rng.randint(2, 4)):
                    sheet.icon(x0 + pad + sheet.dp(12 + 48 * i), y + sheet.dp(14), 22, p.muted)
                y += sheet.dp(32)
        sheet.label("Block", Box(x0, card_top, x1, min(bottom, y)))
        y += sheet.dp(rng.choice((4, 8, 12, 20)))


def picture_grid(sheet: Sheet, top: float, bottom: float) -> None:
    rng = sheet.rng
    columns = rng.choice((2, 3, 3, 4))
    gap = sheet.dp(rng.choice((1, 2, 4, 8)))
    w = (sheet.width - gap * (columns + 1)) / columns
    h = w * rng.choice((1.0, 1.0, 1.3, 0.75))
    captions = columns <= 3 and rng.random() < 0.4
    y = top + gap
    while y < bottom:
        for c in range(columns):
            x = gap + c * (w + gap)
            box = Box(x, y, x + w, min(bottom, y + h))
            if box.height < sheet.dp(8):
                continue
            sheet.picture(box, radius=sheet.dp(rng.choice((0, 0, 8))))
            if captions and y + h + sheet.dp(40) < bottom:
                sheet.text(x, y + h + sheet.dp(6), label(rng, sheet.script), 14, sheet.palette.text, max_width=w)
                sheet.text(
                    x, y + h + sheet.dp(24), f"${rng.randint(3, 300)}.{rng.randint(0, 99):02d}", 13, sheet.palette.muted
                )
        y += h + gap + (sheet.dp(46) if captions else 0)


def article(sheet: Sheet, top: float, bottom: float) -> None:
    p, rng = sheet.palette, sheet.rng
    pad = sheet.dp(16)
    y = top + pad
    sheet.text(
        pad, y, sentence(rng, rng.randint(4, 8), sheet.script), 24, p.text, bold=True, max_width=sheet.width - 2 * pad
    )
    y += sheet.dp(40)
    sheet.text(pad, y, f"{label(rng)} · {rng.randint(2, 59)} min", 13, p.muted)
    y += sheet.dp(28)
    while y < bottom - sheet.dp(30):
        if rng.random() < 0.3:
            h = min(bottom - y, sheet.dp(rng.uniform(150, 240)))
            sheet.picture(Box(pad if rng.random() < 0.5 else 0, y, sheet.width - pad, y + h), "photo")
            y += h + pad
            continue
        lines = rng.randint(2, 6)
        size = rng.choice((14, 15, 16, 17))
        box = sheet.paragraph(pad, y, sheet.width - 2 * pad, sentence(rng, 60), size, lines)
        if box is None or box.y1 >= bottom:
            break
        y = box.y1 + sheet.dp(14)
        if sheet.script != "latin" and rng.random() < 0.5 and y < bottom - sheet.dp(30):
            box = sheet.text(
                pad,
                y,
                sentence(rng, 9, sheet.script),
                size,
                p.text,
                max_width=sheet.width - 2 * pad,
                script=sheet.script,
            )
            y = (box.y1 if box else y) + sheet.dp(14)


def chat(sheet: Sheet, top: float, bottom: float) -> None:
    p, rng = sheet.palette, sheet.rng
    field_h = sheet.dp(48)
    y = top + sheet.dp(12)
    while y < bottom - field_h - sheet.dp(70):
        mine = rng.random() < 0.5
        face = sheet.font(15)
        text = sentence(rng, rng.randint(2, 9), sheet.script if rng.random() < 0.3 else "latin")
        width = min(face.getlength(text) + sheet.dp(28), sheet.width * 0.72)
        height = sheet.dp(38)
        x0 = sheet.width - sheet.dp(12) - width if mine else sheet.dp(56)
        if not mine:
            sheet.picture(Box(sheet.dp(10), y + height - sheet.dp(36), sheet.dp(46), y + height), "avatar", circle=True)
        sheet.rect(
            Box(x0, y, x0 + width, y + height),
            p.accent if mine else p.surface if not p.dark else p.divider,
            sheet.dp(18),
        )
        sheet.text(
            x0 + sheet.dp(14),
            y + height / 2,
            text,
            15,
            p.on_accent if mine else p.text,
            anchor="lm",
            max_width=width - sheet.dp(28),
        )
        y += height + sheet.dp(rng.choice((6, 10, 18)))
    fy = bottom - field_h - sheet.dp(8)
    text_field(sheet, Box(sheet.dp(12), fy, sheet.width - sheet.dp(64), fy + field_h), search=False)
    sheet.icon(sheet.width - sheet.dp(34), fy + field_h / 2, 26, p.accent, "send")


def form(sheet: Sheet, top: float, bottom: float) -> None:
    p, rng = sheet.palette, sheet.rng
    pad = sheet.dp(rng.choice((16, 24, 32)))
    y = top + sheet.dp(16)
    if rng.random() < 0.5:
        sheet.text(
            pad,
            y,
            rng.choice(("Sign in", "Create account", "Checkout", "Your details", "Log in")),
            26,
            p.text,
            bold=True,
        )
        y += sheet.dp(48)
    for _ in range(rng.randint(1, 4)):
        if y + sheet.dp(120) > bottom:
            break
        if rng.random() < 0.5:
            sheet.text(pad, y, label(rng), 13, p.muted)
            y += sheet.dp(20)
        text_field(sheet, Box(pad, y, sheet.width - pad, y + sheet.dp(52)))
        y += sheet.dp(68)
    for _ in range(rng.randint(0, 3)):
        if y + sheet.dp(100) > bottom:
            break
        y = check_row(sheet, pad, sheet.width - pad, y, radio=rng.random() < 0.3)
    y += sheet.dp(12)
    if y + sheet.dp(52) < bottom:
        button(sheet, Box(pad, y, sheet.width - pad, y + sheet.dp(rng.choice((40, 48, 52)))), style="filled")
        y += sheet.dp(64)
    if y + sheet.dp(40) < bottom and rng.random() < 0.6:
        button(
            sheet,
            Box(sheet.width / 2 - sheet.dp(90), y, sheet.width / 2 + sheet.dp(90), y + sheet.dp(36)),
            style="text",
        )
