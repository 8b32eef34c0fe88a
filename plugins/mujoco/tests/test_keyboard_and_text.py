"""What the actuator reads off the perceived screen: the keys inside a Keyboard box, the back button,
and whether the text it typed is the text the camera sees."""

import numpy as np

from periguru.elements import Element
from periguru.geometry import Box
from periguru.screen import Screen
from periguru.sim.runtime.keyboard import keyboard_keys, plan_typing
from periguru_mujoco.actuator import _ends_on_letters, _next_state, _similarity, back_button
from periguru_mujoco.keyboard_keys import perceived_keys


def test_the_standard_layout_fitted_to_the_keyboard_box_finds_every_key():
    dp, top = 2.625, 1597.0
    for page, shift in (("letters", False), ("letters", True), ("symbols", False)):
        truth = keyboard_keys(1080, top, dp, page, shift)
        box = Box(0, min(k.box.y0 for k in truth), 1080, max(k.box.y1 for k in truth))
        seen = perceived_keys(box, 1080, page, shift)
        for key in truth:
            c, d = key.box.center, seen[key.code].center
            assert np.hypot(c.x - d.x, c.y - d.y) < 1.0, key.code


def test_the_keyboard_state_follows_shift_and_the_symbol_page():
    codes = plan_typing("Hi 2u")
    page, shift = "letters", False
    for code in codes:
        page, shift = _next_state(code, page, shift)
    assert (page, shift) == ("letters", False)
    assert not _ends_on_letters(plan_typing("at 2"))
    assert _ends_on_letters(plan_typing("Hello"))


def test_the_back_button_is_the_perceived_one_or_where_android_draws_it():
    screen = Screen(image=None, width=1080, height=2340)
    dp = 1080 / 411.43
    where = back_button(screen, dp)
    assert abs(where.x - 270) < 1 and abs(where.y - (2340 - 24 * dp)) < 1
    screen.elements = [Element(1, "Icon", Box(250, 2250, 300, 2300))]
    assert back_button(screen, dp).x == 275


def test_typed_text_is_matched_with_ocr_slack_but_not_a_wrong_letter():
    assert _similarity("Ocean 2", "Search: Ocean 2") == 1.0
    assert _similarity("Ocean", "Ovean") < 0.92
    assert _similarity("hello world", "hello world") == 1.0
    assert _similarity("x", "") == 0.0


def test_the_text_cursor_read_after_the_typed_text_is_not_taken_for_a_character():
    from periguru_mujoco.actuator import _without_cursor

    assert _without_cursor("Ocean]", "Ocean") == "Ocean"
    assert _without_cursor("Ocean| ", "Ocean") == "Ocean"
    assert _without_cursor("Congrats!!", "Congrats!") == "Congrats!"
    assert _without_cursor("Congrats!", "Congrats!") == "Congrats!"  # the text's own last character stays
    assert _without_cursor("Ocea", "Ocean") == "Ocea"
