"""Controls of varied training screens, each labelled as the detector learns it: Android and iOS
switches (Switch), segmented controls and buttons (TextButton), text fields and search pills
(EditText), checkbox and radio rows (CheckedTextView) and page dots (PageIndicator)."""

from __future__ import annotations

from ....geometry import Box
from .sheet import Sheet
from .words import label


def switch(sheet: Sheet, right: float, cy: float, ios: bool, on: bool | None = None) -> Box | None:
    p = sheet.palette
    on = sheet.rng.random() < 0.5 if on is None else on
    if ios:
        w, h = sheet.dp(51), sheet.dp(31)
        box = Box(right - w, cy - h / 2, right, cy + h / 2)
        sheet.rect(box, (52, 199, 89) if on and sheet.rng.random() < 0.7 else (p.accent if on else p.divider), h / 2)
        r = h / 2 - sheet.dp(2)
        kx = box.x1 - h / 2 if on else box.x0 + h / 2
        sheet.draw.ellipse((kx - r, cy - r, kx + r, cy + r), fill=(255, 255, 255))
    else:
        w, h = sheet.dp(sheet.rng.choice((36, 52))), sheet.dp(sheet.rng.choice((14, 32)))
        box = Box(right - w, cy - h / 2, right, cy + h / 2)
        sheet.rect(box, p.accent if on else p.divider, h / 2)
        r = max(h / 2 - sheet.dp(4), sheet.dp(10)) if h > sheet.dp(20) else sheet.dp(10)
        kx = box.x1 - r if on else box.x0 + r
        sheet.draw.ellipse(
            (kx - r, cy - r, kx + r, cy + r), fill=(255, 255, 255) if not on or h > sheet.dp(20) else p.accent
        )
        box = Box(min(box.x0, kx - r), min(box.y0, cy - r), max(box.x1, kx + r), max(box.y1, cy + r))
    return sheet.label("Switch", box)


def segmented(sheet: Sheet, x0: float, x1: float, top: float) -> float:
    """An iOS segmented control: two to four segments, one selected; each segment a TextButton."""
    p = sheet.palette
    count = sheet.rng.randint(2, 4)
    h = sheet.dp(32)
    outer = Box(x0, top, x1, top + h)
    sheet.rect(outer, p.divider, sheet.dp(8))
    chosen = sheet.rng.randrange(count)
    w = (x1 - x0) / count
    for i in range(count):
        seg = Box(x0 + i * w + sheet.dp(2), top + sheet.dp(2), x0 + (i + 1) * w - sheet.dp(2), top + h - sheet.dp(2))
        if i == chosen:
            sheet.rect(seg, p.surface, sheet.dp(7))
        sheet.text(
            seg.center.x,
            seg.center.y,
            label(sheet.rng),
            13,
            p.text,
            bold=i == chosen,
            anchor="mm",
            max_width=w * 0.85,
            cls=None,
        )
        sheet.label("TextButton", seg)
    return top + h


def button(sheet: Sheet, box: Box, text: str | None = None, style: str | None = None) -> Box | None:
    """A filled, outlined, tonal or text-only button."""
    p = sheet.palette
    style = style or sheet.rng.choice(("filled", "filled", "outlined", "tonal", "text"))
    radius = sheet.rng.choice((box.height / 2, sheet.dp(8), sheet.dp(4), sheet.dp(12)))
    ink = p.accent
    if style == "filled":
        sheet.rect(box, p.accent, radius)
        ink = p.on_accent
    elif style == "outlined":
        sheet.rect(box, None, radius, p.accent, max(1, round(sheet.dp(1))))
    elif style == "tonal":
        sheet.rect(box, p.divider, radius)
        ink = p.text
    text = text or label(sheet.rng, sheet.script)
    drawn = sheet.text(
        box.center.x, box.center.y, text, 15, ink, bold=True, anchor="mm", max_width=box.width * 0.9, cls=None
    )
    if style == "text" and drawn is not None:
        box = Box(drawn.x0 - sheet.dp(8), box.y0, drawn.x1 + sheet.dp(8), box.y1)
    return sheet.label("TextButton", box)


def text_field(sheet: Sheet, box: Box, search: bool = False) -> Box | None:
    """A search pill, an outlined or underlined field, with a hint or a value."""
    p = sheet.palette
    style = "pill" if search else sheet.rng.choice(("outlined", "underlined", "filled"))
    if style == "pill":
        sheet.rect(box, p.surface if not p.dark else p.divider, box.height / 2)
        sheet.icon(box.x0 + box.height / 2 + sheet.dp(4), box.center.y, 22, p.muted, "search")
        if sheet.rng.random() < 0.5:
            sheet.icon(box.x1 - box.height / 2 - sheet.dp(4), box.center.y, 22, p.muted, "mic")
        start = box.x0 + box.height + sheet.dp(8)
    elif style == "outlined":
        sheet.rect(box, None, sheet.dp(4), p.muted, max(1, round(sheet.dp(1))))
        start = box.x0 + sheet.dp(14)
    elif style == "filled":
        sheet.rect(box, p.divider, sheet.dp(6))
        start = box.x0 + sheet.dp(14)
    else:
        sheet.draw.line((box.x0, box.y1 - 1, box.x1, box.y1 - 1), fill=p.muted, width=max(1, round(sheet.dp(1))))
        start = box.x0 + sheet.dp(4)
    hint = label(sheet.rng, sheet.script) if sheet.rng.random() < 0.5 else "Search" if search else label(sheet.rng)
    sheet.text(start, box.center.y, hint, 16, p.muted, anchor="lm", max_width=box.x1 - start - sheet.dp(40), cls=None)
    return sheet.label("EditText", box)


def check_row(sheet: Sheet, x0: float, x1: float, top: float, radio: bool = False) -> float:
    """A checkbox or radio button with its label: one CheckedTextView over both."""
    p = sheet.palette
    h = sheet.dp(48)
    cy = top + h / 2
    s = sheet.dp(18)
    checked = sheet.rng.random() < 0.5
    left_box = sheet.rng.random() < 0.7
    bx = x0 + sheet.dp(4) if left_box else x1 - sheet.dp(4) - s
    if radio:
        sheet.draw.ellipse(
            (bx, cy - s / 2, bx + s, cy + s / 2),
            outline=p.accent if checked else p.muted,
            width=max(1, round(sheet.dp(2))),
        )
        if checked:
            q = s * 0.25
            sheet.draw.ellipse((bx + q, cy - s / 2 + q, bx + s - q, cy + s / 2 - q), fill=p.accent)
    else:
        sheet.rect(
            Box(bx, cy - s / 2, bx + s, cy + s / 2),
            p.accent if checked else None,
            sheet.dp(2),
            p.accent if checked else p.muted,
            max(1, round(sheet.dp(2))),
        )
        if checked:
            sheet.draw.line(
                (bx + s * 0.2, cy, bx + s * 0.42, cy + s * 0.22, bx + s * 0.8, cy - s * 0.25),
                fill=p.on_accent,
                width=max(1, round(sheet.dp(2))),
            )
    tx = bx + s + sheet.dp(14) if left_box else x0 + sheet.dp(4)
    text = sheet.text(
        tx, cy, label(sheet.rng, sheet.script), 16, p.text, anchor="lm", max_width=x1 - x0 - s - sheet.dp(40), cls=None
    )
    right = max(bx + s, text.x1 if text else bx + s)
    sheet.label("CheckedTextView", Box(min(bx, tx), cy - s, right, cy + s))
    return top + h


def page_dots(sheet: Sheet, cx: float, cy: float, on_dark: bool = False) -> Box | None:
    count = sheet.rng.randint(2, 6)
    r, gap = sheet.dp(sheet.rng.choice((3, 4))), sheet.dp(sheet.rng.choice((10, 14)))
    x0 = cx - (count - 1) * gap / 2
    chosen = sheet.rng.randrange(count)
    light, dim = ((255, 255, 255), (170, 170, 170)) if on_dark else (sheet.palette.accent, sheet.palette.divider)
    for i in range(count):
        x = x0 + i * gap
        sheet.draw.ellipse((x - r, cy - r, x + r, cy + r), fill=light if i == chosen else dim)
    return sheet.label(
        "PageIndicator",
        Box(x0 - r - sheet.dp(2), cy - r - sheet.dp(2), x0 + (count - 1) * gap + r + sheet.dp(2), cy + r + sheet.dp(2)),
    )
