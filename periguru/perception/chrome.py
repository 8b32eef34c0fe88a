"""The phone's own bars around the app: the status bar (clock, signal, battery) and the system
navigation bar (back, home, recents) are not part of the app and are dropped; the app bar
(toolbar) becomes an `UpperTaskBar` holding its icons and title.

Sizes are Android's, in dp: phones are about 411 dp across their shorter side, the status bar is
24 dp tall, the navigation bar 48 dp, a toolbar 64 dp (112 dp when large) with its icons centred
28 dp from the edges and its title starting at 16 or 72 dp (Material guidelines)."""

from __future__ import annotations

import re
from statistics import median

from ..elements import Element
from ..geometry import Box

DP_ACROSS = 411.0
STATUS_BAR_DP, NAV_BAR_DP, TOOLBAR_DP, LARGE_TOOLBAR_DP = 24, 48, 64, 112
HEADLINE_SIZE = 1.35  # a large bar's headline is this much taller than the screen's usual line


def dp(size: tuple[int, int]) -> float:
    """Pixels per dp, assuming a phone of usual width (density variations stay within ~12%)."""
    return min(size) / DP_ACROSS


def bar_scale(status_bottom: float, size: tuple[int, int]) -> float:
    """The display's size setting (compact, large), read from the status bar's height: bars and
    tabs scale with it."""
    if status_bottom <= 0:
        return 1.0
    return min(1.2, max(0.85, status_bottom / (STATUS_BAR_DP * dp(size))))


def status_bar_bottom(elements: list[Element], size: tuple[int, int]) -> float:
    """The status bar's contents are centred in it: its bottom lies at twice their centre line."""
    unit = dp(size)
    inside = [e.box for e in elements if e.box.y0 <= 12 * unit and e.box.y1 <= 36 * unit]
    if not inside:
        return 0.0
    return min(34 * unit, max(18 * unit, 2 * median(b.center.y for b in inside)))


CLOCK = re.compile(r"(\S\s)?\d{1,2}:\d{2}(\D|$)")  # maybe after a glyph read as a letter ("E 1:50 PM")
CLOCK_TOP_DP, CLOCK_BOTTOM_DP = 28, 56  # a status bar is 24 dp tall, up to ~52 dp beside a camera cutout


def clock_row_bottom(elements: list[Element], size: tuple[int, int], top: float) -> float:
    """The status bar's bottom read from its clock ("8:17", "12:00 PM") when its icons alone did not
    show it (a tall bar beside a camera cutout, an iOS bar): the topmost element, a time, at the
    screen's top edge; the bar's contents are centred in it. Else `top`."""
    unit = dp(size)
    texts = [e for e in elements if e.cls in ("Text", "TextButton") and CLOCK.match(e.text.strip())]
    clock = min(texts, key=lambda e: e.box.y0, default=None)
    if clock is None or clock.box.y0 > CLOCK_TOP_DP * unit or clock.box.y1 > CLOCK_BOTTOM_DP * unit:
        return top
    if clock.box.center.y <= top or any(e.box.center.y < clock.box.y0 for e in elements):
        return top
    return max(top, min(2 * clock.box.center.y, clock.box.y1 + clock.box.height))


def nav_bar_top(elements: list[Element], size: tuple[int, int]) -> float:
    """The top of a navigation bar at the bottom edge (1 to 5 small marks on one line), else the height."""
    width, height = size
    unit = dp(size)
    marks = [e for e in elements if e.box.y0 >= height - 56 * unit and e.box.height <= 30 * unit]
    if _tab_labels(marks, unit):  # a bottom tab row's labels, on a screenshot without a nav bar
        return float(height)
    inside = [e.box for e in marks]
    if not 1 <= len(inside) <= 5:
        return float(height)
    centre = median(b.center.y for b in inside)
    if any(abs(b.center.y - centre) > 4 * unit for b in inside) or any(b.width > 0.4 * width for b in inside):
        return float(height)
    return max(height - 56 * unit, 2 * centre - height)


def _tab_labels(marks: list[Element], unit: float) -> int:
    """Words among the marks at the bottom edge: a navigation bar holds none."""
    return sum(e.cls == "Text" and e.box.height >= 6 * unit and e.box.width >= 1.5 * e.box.height for e in marks)


def within(elements: list[Element], top: float, bottom: float) -> list[Element]:
    return [e for e in elements if top < e.box.center.y < bottom]


def _anchored(element: Element, width: float, unit: float) -> bool:
    box = element.box
    if element.cls == "Icon":
        return abs(box.center.x - 28 * unit) <= 10 * unit or abs(box.center.x - (width - 28 * unit)) <= 10 * unit
    if element.cls == "Text":
        return (
            min(abs(box.x0 - 16 * unit), abs(box.x0 - 72 * unit)) <= 8 * unit
            or abs(box.center.x - width / 2) <= 8 * unit
        )
    return False


def app_bar(elements: list[Element], size: tuple[int, int], top: float, scale: float = 1.0) -> Element | None:
    """An `UpperTaskBar` when icons or a title sit where a toolbar puts them, right under `top`
    (sizes in dp times `scale`, the display's size setting)."""
    width, _ = size
    unit = dp(size) * scale
    row = top + TOOLBAR_DP / 2 * unit
    in_row = [e for e in elements if abs(e.box.center.y - row) <= 8 * unit and e.box.height <= 40 * unit]
    if not any(_anchored(e, width, unit) for e in in_row):
        blank = STATUS_BAR_DP * dp(size)  # a status bar with nothing in it (a screenshot tool blanked it)
        if top <= 0 and not any(e.box.center.y < blank for e in elements):
            return app_bar(elements, size, blank, scale)
        return None
    bottom = top + TOOLBAR_DP * unit
    texts = [e.box.height for e in elements if e.cls == "Text"]
    large = HEADLINE_SIZE * median(texts) if texts else 0.0  # not the first line of a list under the bar
    headline = [
        e
        for e in elements
        if e.cls == "Text"
        and abs(e.box.x0 - 16 * unit) <= 8 * unit
        and bottom < e.box.y1 <= top + (LARGE_TOOLBAR_DP - 8) * unit
        and e.box.y0 >= bottom - 8 * unit
        and e.box.height >= large
    ]
    if headline:
        bottom = top + LARGE_TOOLBAR_DP * unit
    return Element(0, "UpperTaskBar", Box(0, top, width, bottom), source="chrome")


def without_bar_shape(elements: list[Element], toolbar: Element | None) -> list[Element]:
    """A button the detector found where the toolbar is (a floating bar's rounded shape) is the
    bar itself: it holds the bar's title and icons rather than being one button (a field there,
    a search bar, stays a field)."""
    if toolbar is None:
        return elements
    return [e for e in elements if not (e.cls == "TextButton" and e.box.iou(toolbar.box) >= BAR_SHAPE_IOU)]


BAR_SHAPE_IOU = 0.7
TABS_DP = 48


def tab_row(elements: list[Element], size: tuple[int, int], top: float, scale: float = 1.0) -> float:
    """Texts on one line in the 48 dp band under the bars are tabs: `TextButton`s filling their cells,
    equal cells when the labels sit at equal steps (fixed tabs), else each label plus 16 dp a side.
    Returns the bottom of the tabs (`top` when there are none)."""
    width, _ = size
    unit = dp(size) * scale
    row = top + TABS_DP / 2 * unit
    band = [e for e in elements if top - 4 * unit < e.box.center.y < top + (TABS_DP + 4) * unit]
    labels = sorted(
        (e for e in band if e.cls == "Text" and abs(e.box.center.y - row) <= 6 * unit), key=lambda e: e.box.x0
    )
    if len(labels) < 2 or len(labels) < len(band) or any(e.box.height > 32 * unit for e in labels):
        return top
    step = width / len(labels)
    fixed = all(abs(e.box.center.x - (i + 0.5) * step) <= 12 * unit for i, e in enumerate(labels))
    for i, label in enumerate(labels):
        if fixed:
            x0, x1 = i * step, (i + 1) * step
        else:
            x0, x1 = max(0.0, label.box.x0 - 16 * unit), min(float(width), label.box.x1 + 16 * unit)
        label.cls, label.box = "TextButton", Box(x0, top, x1, top + TABS_DP * unit)
    return top + TABS_DP * unit
