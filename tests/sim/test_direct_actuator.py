"""The `direct` actuator: actions become touches on the phone, with clear feedback when they can't."""

import pytest
from sim_helpers import find

from periguru.actions import Back, Cell, LongPress, Scroll, Tap, Text
from periguru.elements import Element
from periguru.errors import PluginError
from periguru.geometry import Box, Point
from periguru.plugins import get_registry
from periguru.screen import Screen
from periguru.session import Session
from periguru.sim.runtime.ground_truth import element_of, ground_truth_screen
from periguru.sim.runtime.phone import Phone


def actuator_for(phone, **params):
    return get_registry().create("actuator", {"name": "direct", **params}, Session(run_dir=".", phone=phone))


def perceived(*elements, width=1080, height=2340):
    return Screen(image=None, width=width, height=height, elements=list(elements))


def test_tap_an_element_by_id_at_its_centre():
    phone = Phone("news")
    box = find(phone, list="articles", index=2).bounds
    outcome = actuator_for(phone).perform(Tap(7), perceived(Element(7, "ListItem", box)))
    assert outcome.ok and outcome.point == box.center and (outcome.changed, outcome.reason) == (True, "")
    assert phone.state["current"]["id"] == "a3"


def test_an_unknown_id_is_feedback_not_a_touch():
    phone = Phone("news")
    outcome = actuator_for(phone).perform(Tap(17), perceived())
    assert not outcome.ok and outcome.reason == "no_element" and outcome.changed is False
    assert outcome.feedback.startswith("there is no element 17 on this screen")
    assert phone.state["taps"] == 0


def test_a_grid_cell_is_rejected():
    outcome = actuator_for(Phone("news")).perform(Tap(Cell(3)), perceived())
    assert not outcome.ok and "grid formatter" in outcome.feedback and outcome.reason == "bad_target"


def test_text_needs_a_keyboard():
    phone = Phone("shop")
    outcome = actuator_for(phone).perform(Text("milk"), perceived())
    assert not outcome.ok and outcome.feedback == "no keyboard on screen: tap a text field first"
    assert outcome.reason == "no_keyboard"


def test_text_types_on_the_keyboard_and_refuses_what_it_cannot_type():
    phone = Phone("shop")
    actuator = actuator_for(phone)
    field = find(phone, id="search").bounds
    assert actuator.perform(Tap(1), perceived(Element(1, "EditText", field))).ok
    assert actuator.perform(Text("Honey 2"), perceived()).ok
    assert phone.state["query"] == "Honey 2"
    outcome = actuator.perform(Text("crème"), perceived())
    assert not outcome.ok and "'è'" in outcome.feedback and outcome.reason == "cannot_type"


def test_snapping_moves_a_near_miss_onto_the_nearest_interactive_element():
    near_miss = Point(1075, 150)  # right of the toolbar's cart icon, on nothing clickable
    phone = Phone("shop")
    outcome = actuator_for(phone, snap_to_interactive=False).perform(Tap(near_miss), perceived())
    assert not outcome.ok and "touched nothing" in outcome.feedback and outcome.reason == "touched_nothing"
    phone = Phone("shop")
    outcome = actuator_for(phone).perform(Tap(near_miss), perceived())
    assert outcome.ok and phone.screen_name == "cart"


def test_points_from_a_smaller_perceived_image_are_scaled_to_the_phone():
    phone = Phone("news")
    box = find(phone, list="articles", index=0).bounds
    half = Box(box.x0 / 2, box.y0 / 2, box.x1 / 2, box.y1 / 2)
    outcome = actuator_for(phone).perform(Tap(3), perceived(Element(3, "ListItem", half), width=540, height=1170))
    assert outcome.ok and phone.screen_name == "article"


def test_long_press_scroll_and_back():
    phone = Phone("news")
    actuator = actuator_for(phone)
    box = find(phone, list="articles", index=1).bounds
    assert actuator.perform(LongPress(4), perceived(Element(4, "ListItem", box))).ok
    assert phone.state["modal"] == "article_menu"
    assert actuator.perform(Back(), perceived()).ok and phone.state["modal"] is None
    outcome = actuator.perform(Scroll("down"), perceived())
    assert outcome.ok and outcome.point.y > outcome.end_point.y
    assert phone._state.scroll_of("body") > 0
    outcome = actuator.perform(Scroll("up"), perceived())
    outcome = actuator.perform(Scroll("up"), perceived())
    assert outcome.ok and "nothing moved" in outcome.feedback
    assert (outcome.changed, outcome.reason) == (False, "cannot_scroll")


def test_scroll_over_a_target_list():
    phone = Phone("news")
    screen, by_id = ground_truth_screen(phone)
    featured = element_of(by_id, find(phone, id="featured"))
    assert actuator_for(phone).perform(Scroll("right", featured), screen).ok
    assert phone.state["featured_page"] == 1


def test_without_a_simulated_phone_it_says_so():
    with pytest.raises(PluginError, match="simulated phone"):
        get_registry().create("actuator", {"name": "direct"}, Session(run_dir="."))
