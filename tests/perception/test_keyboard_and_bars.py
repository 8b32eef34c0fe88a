"""The soft keyboard, the system bars and the app bar."""

import pytest

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perception.chrome import app_bar, nav_bar_top, status_bar_bottom, tab_row

SIZE = (1080, 2340)


def el(cls, x0, y0, x1, y1, text=""):
    return Element(0, cls, Box(x0, y0, x1, y1), text=text)


@pytest.mark.slow
def test_an_open_keyboard_is_one_element_and_its_keys_stay_out(perception, painted_keyboard):
    screen = perception.perceive(painted_keyboard.image)
    keyboard = screen.keyboard
    assert keyboard is not None and keyboard.box.iou(painted_keyboard.keyboard) > 0.85
    assert keyboard.children == []
    texts = [e.text for e in screen.walk() if e.text]
    assert not any(len(t) == 1 and t.isalpha() for t in texts)  # no key letters in the document
    assert "Alice Johnson" in texts


@pytest.mark.slow
def test_no_keyboard_when_none_is_shown(perceived):
    assert perceived.keyboard is None


@pytest.mark.slow
def test_the_status_bar_is_dropped(perceived, painted):
    texts = [e.text for e in perceived.walk()]
    assert "12:30" not in texts
    assert all(e.box.center.y > painted.status_bar.y1 for e in perceived.walk())


def test_status_and_navigation_bars_are_found_from_their_marks():
    status = [el("Text", 52, 5, 125, 58, "7:09"), el("Icon", 917, 10, 959, 52)]
    nav = [el("Icon", 236, 2243, 304, 2311), el("Icon", 506, 2243, 574, 2311), el("Icon", 776, 2243, 844, 2311)]
    body = [el("Text", 42, 400, 600, 460, "Hello")]
    elements = status + nav + body
    assert 55 <= status_bar_bottom(elements, SIZE) <= 70
    assert 2200 <= nav_bar_top(elements, SIZE) <= 2230
    assert nav_bar_top(body, SIZE) == 2340 and status_bar_bottom(body, SIZE) == 0


def test_a_toolbar_becomes_an_upper_task_bar_holding_its_icons(perceived):
    bar = next(e for e in perceived.walk() if e.cls == "UpperTaskBar")
    assert bar.box.y0 < 120 and 200 < bar.box.y1 < 300 and bar.box.width == 1080
    assert {c.cls for c in bar.children} >= {"Icon", "Text"}
    assert "Contacts" in [c.text for c in bar.children]


def test_labels_in_the_band_under_the_toolbar_are_tabs():
    labels = [
        el("Text", 79, 269, 137, 321, "Top"),
        el("Text", 277, 268, 370, 321, "World"),
        el("Text", 467, 269, 613, 320, "Business"),
        el("Text", 717, 268, 794, 321, "Tech"),
        el("Text", 908, 269, 1038, 320, "Science"),
    ]
    bottom = tab_row(labels, SIZE, 231)
    assert 350 < bottom < 365
    assert [e.cls for e in labels] == ["TextButton"] * 5
    assert labels[1].box.iou(Box(216, 231, 432, 357)) > 0.9  # fixed tabs: equal cells


def test_no_app_bar_without_toolbar_marks():
    assert app_bar([el("Text", 300, 400, 700, 460, "Welcome")], SIZE, 63) is None
