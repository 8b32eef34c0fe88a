"""Rendering: real phone-sized pixels, deterministic for a seed and a theme, different across looks."""

import numpy as np
import pytest
from sim_helpers import all_nodes, find

from periguru.errors import PeriguruError
from periguru.sim.render.themes import parse_theme, theme_names
from periguru.sim.runtime.phone import Phone


def test_a_screenshot_is_an_rgb_phone_screen():
    image = Phone("news").screenshot()
    assert image.shape == (2340, 1080, 3) and image.dtype == np.uint8
    small = Phone("news", size=(720, 1600)).screenshot()
    assert small.shape == (1600, 720, 3)


def test_rendering_is_deterministic_for_a_seed_and_a_theme():
    a = Phone("shop", theme="ocean-dark", seed=7).screenshot()
    b = Phone("shop", theme="ocean-dark", seed=7).screenshot()
    assert np.array_equal(a, b)
    phone = Phone("shop", theme="ocean-dark", seed=7)
    assert np.array_equal(phone.render(), a)


def test_the_seed_and_the_theme_change_the_picture():
    base = Phone("shop", seed=1).screenshot()
    assert not np.array_equal(base, Phone("shop", seed=2).screenshot())
    assert not np.array_equal(base, Phone("shop", seed=1, theme="dark").screenshot())


def test_dark_themes_are_dark_and_light_themes_light():
    light = Phone("news", theme="light").screenshot().mean()
    dark = Phone("news", theme="dark").screenshot().mean()
    assert light > 170 > 90 > dark


def test_text_icons_and_images_leave_ink_where_the_ground_truth_says():
    phone = Phone("news")
    image = phone.screenshot().astype(int)
    background = np.array(phone.theme.background)
    checked = 0
    for node in all_nodes(phone):
        if node.vins in ("Text", "Icon", "Image") and node.bounds.area > 100 and node.fully_visible:
            x0, y0, x1, y1 = node.bounds.rounded()
            patch = image[y0:y1, x0:x1]
            assert np.abs(patch - background).sum(axis=2).max() > 60, node.describe()
            checked += 1
    assert checked > 20


@pytest.mark.parametrize("theme", theme_names())
def test_every_listed_theme_renders(theme):
    phone = Phone("shop", theme=theme, size=(720, 1600))
    assert phone.screenshot().std() > 10


def test_a_bad_theme_or_size_is_a_clear_error():
    with pytest.raises(PeriguruError, match="unknown theme 'neon'"):
        parse_theme("neon")
    with pytest.raises(PeriguruError, match="between 240 and 4096"):
        Phone("news", size=(100, 200))
    with pytest.raises(PeriguruError, match="unknown app 'nope'"):
        Phone("nope")
    with pytest.raises(PeriguruError, match="no state variable 'bogus'"):
        Phone("news", state={"bogus": 1})


def test_ground_truth_classes_are_the_element_classes():
    from periguru.elements import ELEMENT_CLASSES

    seen = set()
    for app in ("news", "shop"):
        nodes = all_nodes(Phone(app))
        assert {n.vins for n in nodes} - {""} <= set(ELEMENT_CLASSES)
        seen |= {n.vins for n in nodes}
    assert {
        "Text",
        "Icon",
        "Image",
        "List",
        "ListItem",
        "UpperTaskBar",
        "EditText",
        "PageIndicator",
        "TextButton",
    } <= seen


def test_only_what_is_on_screen_is_in_the_ground_truth():
    phone = Phone("news")
    items = [n for n in all_nodes(phone) if n.vins == "ListItem" and n.list_id == "articles"]
    assert 2 <= len(items) <= 5
    for node in all_nodes(phone):
        b = node.bounds
        assert 0 <= b.x0 < b.x1 <= 1080 and 0 <= b.y0 < b.y1 <= 2340


def test_the_status_bar_and_navigation_bar_are_there():
    phone = Phone("shop")
    assert find(phone, desc="Back").bounds.y0 > 2200
    assert find(phone, id="clock").bounds.y1 < 70
