"""The soft keyboard: it opens on focus and types what its keys are tapped for."""

import pytest
from sim_helpers import find, tap_node
from sim_helpers import type_text as type_keys

from periguru.sim.runtime.keyboard import find_key, keyboard_keys, plan_typing
from periguru.sim.runtime.phone import Phone


def test_plan_typing_uses_shift_for_capitals_and_the_symbols_page():
    assert plan_typing("ab") == ["a", "b"]
    assert plan_typing("Hi") == ["shift", "H", "i"]
    assert plan_typing("a1b") == ["a", "symbols", "1", "letters", "b"]
    assert plan_typing("a b,c.") == ["a", "space", "b", ",", "c", "."]
    with pytest.raises(ValueError, match="no key for 'é'"):
        plan_typing("café")


def test_keys_tile_the_keyboard_without_overlap():
    keys = keyboard_keys(1080, 1500, 2.625, "letters")
    assert {k.code for k in keys} >= set("qwertyuiopasdfghjklzxcvbnm") | {"shift", "space", "enter", "backspace"}
    for a in keys:
        for b in keys:
            assert a is b or a.box.intersection(b.box) == 0


def focused_search():
    phone = Phone("shop")
    assert not phone.keyboard_visible
    tap_node(phone, id="search")
    assert phone.keyboard_visible and phone.state["focus"] == "search"
    assert find(phone, vins="Keyboard")
    return phone


def test_letters_capitals_digits_symbols_and_space():
    phone = focused_search()
    type_keys(phone, "Oat Milk 2% (1l)?")
    assert phone.state["query"] == "Oat Milk 2% (1l)?"
    assert phone.keyboard_page == "symbols"


def test_backspace_and_enter():
    phone = focused_search()
    type_keys(phone, "milkk")
    key = find_key(phone.keyboard_keys(), "backspace")
    phone.tap(key.box.center.x, key.box.center.y)
    assert phone.state["query"] == "milk"
    key = find_key(phone.keyboard_keys(), "enter")
    phone.tap(key.box.center.x, key.box.center.y)
    assert not phone.keyboard_visible and phone.state["query"] == "milk"


def test_enter_runs_the_fields_submit_action():
    phone = Phone("news")
    tap_node(phone, list="articles", index=0)
    tap_node(phone, id="comment_field")
    type_keys(phone, "Nice")
    key = find_key(phone.keyboard_keys(), "enter")
    phone.tap(key.box.center.x, key.box.center.y)
    assert phone.state["comments"] == [{"article": "a1", "text": "Nice"}]
    assert phone.state["comment_draft"] == ""


def test_back_hides_the_keyboard_first():
    phone = focused_search()
    phone.back()
    assert not phone.keyboard_visible and phone.screen_name == "home"


def test_the_body_shrinks_above_the_keyboard_and_the_field_stays_in_view():
    phone = Phone("news")
    tap_node(phone, list="articles", index=0)
    tap_node(phone, id="comment_field")
    field = find(phone, id="comment_field").bounds
    keyboard = find(phone, vins="Keyboard").bounds
    assert field.y1 <= keyboard.y0
