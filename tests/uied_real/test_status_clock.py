"""A status bar its icons did not give away (a tall bar beside a camera cutout, an iOS bar) is
found by its clock: the topmost element, a time, at the screen's top edge."""

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perception.chrome import clock_row_bottom, dp

SIZE = (1080, 2400)
UNIT = dp(SIZE)


def _at(cls: str, x0: float, y0: float, x1: float, y1: float, text: str = "") -> Element:
    return Element(0, cls, Box(x0 * UNIT, y0 * UNIT, x1 * UNIT, y1 * UNIT), text=text)


def test_a_tall_status_bar_ends_at_twice_its_clock_centre():
    clock = _at("Text", 30, 19, 62, 40, "6:53")
    battery = _at("Icon", 360, 21, 390, 38)
    title = _at("Text", 16, 80, 120, 104, "Tools")
    bottom = clock_row_bottom([clock, battery, title], SIZE, 0.0)
    assert abs(bottom - 2 * clock.box.center.y) < 1
    assert battery.box.center.y < bottom < title.box.y0


def test_a_clock_with_an_am_pm_and_glued_glyphs_still_reads_as_the_clock():
    for text in ("1:50 PM", "8:18會", "12:00", "E 1:50 PM"):
        assert clock_row_bottom([_at("Text", 300, 8, 360, 30, text)], SIZE, 0.0) > 0


def test_a_time_in_the_app_or_below_another_element_is_no_status_bar():
    toolbar_time = _at("Text", 16, 60, 60, 84, "10:30")  # too low for a status bar
    assert clock_row_bottom([toolbar_time], SIZE, 0.0) == 0.0
    icon_above = _at("Icon", 100, 2, 120, 14)
    clock = _at("Text", 30, 19, 62, 40, "6:53")
    assert clock_row_bottom([icon_above, clock], SIZE, 0.0) == 0.0
    words = _at("Text", 16, 12, 120, 36, "Library")
    assert clock_row_bottom([words], SIZE, 0.0) == 0.0


def test_a_status_bar_found_by_its_icons_is_kept():
    clock = _at("Text", 30, 4, 62, 20, "9:41")
    assert clock_row_bottom([clock], SIZE, 24 * UNIT) == 24 * UNIT


def test_a_toolbar_under_a_blank_status_bar_is_still_found():
    from periguru.perception.chrome import app_bar

    title = _at("Text", 18, 44, 110, 68, "Library")  # its row centred 56 dp down: 24 blank + 32
    search = _at("Icon", 290, 44, 314, 68)
    bar = app_bar([title, search], SIZE, 0.0)
    assert bar is not None and abs(bar.box.y0 - 24 * UNIT) < 1 and abs(bar.box.y1 - 88 * UNIT) < 1


def test_a_button_shaped_like_the_toolbar_is_the_bar_itself():
    from periguru.perception.chrome import without_bar_shape

    bar = _at("UpperTaskBar", 0, 24, 411, 88)
    pill = _at("TextButton", 6, 28, 405, 84)
    field = _at("EditText", 6, 28, 405, 84, "Search")
    title = _at("Text", 60, 46, 160, 66, "COUNTRIES")
    assert without_bar_shape([pill, field, title], bar) == [field, title]
