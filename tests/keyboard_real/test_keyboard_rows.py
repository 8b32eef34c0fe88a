"""Soft keyboards as real phones draw them (rounded keys with gaps, letters without key shapes, a strip
of suggestions, other scripts) are found in the picture; grids of icons and text are not keyboards."""

import pytest
from drawn_keyboards import ARABIC, CYRILLIC, DARK, LIGHT, icon_grid_screen, keyboard_screen, paragraph_screen
from sim_keyboard import sim_keyboard_widgets

from periguru.perception.keyboard import find_keyboard, touching_keys
from periguru.perception.keyboard_rows import find_keyboard_rows

DRAWN = {
    "light rounded keys": {},
    "dark letters without keys": {"colours": DARK, "keys": False},
    "light letters under a strip": {"keys": False, "strip": True},
    "dark keys, number row, strip": {"colours": DARK, "keys": True, "strip": True, "number_row": True},
    "arabic keys, 1080 wide": {"width": 1080, "height": 1920, "colours": DARK, "rows": ARABIC},
    "cyrillic letters, 480 wide": {"width": 480, "height": 800, "colours": LIGHT, "rows": CYRILLIC, "keys": False},
    "light keys, 1440 wide": {"width": 1440, "height": 3120},
}


@pytest.mark.parametrize("case", DRAWN)
def test_a_drawn_keyboard_is_found_from_its_key_rows(case):
    drawn = keyboard_screen(**DRAWN[case])
    found = find_keyboard_rows(drawn.image)
    assert found is not None
    width = drawn.image.shape[1]
    assert (found.x0, found.x1) == (0, width)
    top = drawn.strip.y0 if drawn.strip else drawn.panel.y0
    assert abs(found.y0 - top) <= 0.02 * width  # the strip of suggestions belongs to the keyboard
    assert drawn.keys_bottom - 0.02 * width <= found.y1 <= drawn.panel.y1  # down through the space bar's row


def test_the_app_above_the_keyboard_stays_out():
    drawn = keyboard_screen(strip=True)
    found = find_keyboard_rows(drawn.image)
    assert found is not None and found.y0 >= drawn.panel.y0 - 2


@pytest.mark.parametrize(
    "drawn",
    [
        icon_grid_screen(),
        icon_grid_screen(columns=12, colours=DARK),
        icon_grid_screen(columns=11, top=0.35),  # a grid that starts above the bottom part
        paragraph_screen(),
    ],
)
def test_a_grid_of_icons_or_a_page_of_text_is_no_keyboard(drawn):
    assert find_keyboard_rows(drawn.image) is None


def test_the_detectors_touching_keys_are_tried_first_and_without_a_picture_only_they():
    image, widgets, size = sim_keyboard_widgets()
    assert find_keyboard(widgets, size) == touching_keys(widgets, size)
    assert find_keyboard(widgets, size, image) == touching_keys(widgets, size)
