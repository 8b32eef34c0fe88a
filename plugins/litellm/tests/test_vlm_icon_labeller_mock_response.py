"""Icon labeller `vlm` through litellm's own `mock_response` (litellm.completion runs for real and
answers with the text given, no network): one request per screen with the icons numbered in one
picture, the reply read per icon, "unknown" left blank, labels kept per crop, a reply that does not
parse or a failed request leaving icons unlabelled with a warning, a missing key named up front,
and the group file."""

import logging

import numpy as np
import pytest
from hydra import compose, initialize_config_module

from periguru.elements import Element
from periguru.errors import PeriguruError
from periguru.geometry import Box
from periguru.plugins import get_registry
from periguru.sim.runtime.node import walk_all
from periguru.sim.runtime.phone import Phone
from periguru_litellm.icon_sheet import CAPTION, CELL, icon_crop, icon_sheet
from periguru_litellm.vlm_icons import VlmIconLabeller


@pytest.fixture(scope="module")
def bazaar():
    phone = Phone("bazaar", theme="slate")
    return phone.screenshot(), [n for n in walk_all(phone.hierarchy()) if n.vins == "Icon"]


def icons(nodes):
    return [Element(i + 1, "Icon", n.bounds) for i, n in enumerate(nodes)]


@pytest.fixture
def openai_key(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-not-a-real-key")


def labeller(reply, **settings) -> VlmIconLabeller:
    return VlmIconLabeller(model="gpt-4o", retries=0, extra={"mock_response": reply}, **settings)


def test_mock_response_names_each_numbered_icon_and_unknown_stays_blank(bazaar, openai_key):
    image, nodes = bazaar
    assert [n.icon for n in nodes[:2]] == ["shopping_cart", "search"]
    elements = icons(nodes[:3])
    reply = 'Here you are:\n```json\n{"1": "Shopping cart", "2": "search", "3": "unknown"}\n```'
    labelled = labeller(reply).label(image, elements)
    assert [e.label for e in labelled] == ["shopping cart", "search", ""]


def test_mock_response_one_request_per_screen_and_a_seen_crop_costs_none(bazaar, openai_key):
    image, nodes = bazaar
    vlm = labeller('{"1": "shopping cart", "2": "search"}')
    vlm.label(image, icons(nodes[:2]))
    assert vlm.requests == 1
    again = vlm.label(image.copy(), icons(nodes[:2]))  # the next screen shows the same two icons
    assert vlm.requests == 1 and [e.label for e in again] == ["shopping cart", "search"]


def test_the_request_carries_one_numbered_picture_of_all_icons(bazaar, openai_key):
    image, nodes = bazaar
    vlm = labeller("{}")
    crops = [icon_crop(image, n.bounds) for n in nodes[:5]]
    messages = vlm.llm.request(vlm.prompt_for(crops))["messages"]
    parts = messages[-1]["content"]
    assert [p["type"] for p in parts] == ["text", "image_url"]
    assert parts[1]["image_url"]["url"].startswith("data:image/png;base64,")
    assert "5 icons" in parts[0]["text"] and '"unknown"' in parts[0]["text"]


def test_mock_response_icons_inside_other_elements_are_labelled_too(bazaar, openai_key):
    image, nodes = bazaar
    card = Element(9, "Card", nodes[0].bounds, children=icons(nodes[:1]))
    vlm = labeller('{"1": "cart"}')
    vlm.label(image, [card, Element(10, "Text", nodes[1].bounds, text="Search")])
    assert card.children[0].label == "cart" and vlm.requests == 1


def test_mock_response_that_does_not_parse_leaves_icons_unlabelled_with_a_warning(bazaar, openai_key, caplog):
    image, nodes = bazaar
    vlm = labeller("Sorry, I can't tell what these are.")
    with caplog.at_level(logging.WARNING, logger="periguru.icon_labeller.vlm"):
        labelled = vlm.label(image, icons(nodes[:2]))
    assert [e.label for e in labelled] == ["", ""]
    assert "names no numbered icon" in caplog.text
    vlm.label(image, icons(nodes[:2]))
    assert vlm.requests == 2  # nothing was remembered: asked again


def test_mock_response_error_leaves_icons_unlabelled_with_a_warning(bazaar, openai_key, caplog):
    image, nodes = bazaar
    vlm = labeller(Exception("the provider is down"))
    with caplog.at_level(logging.WARNING, logger="periguru.icon_labeller.vlm"):
        labelled = vlm.label(image, icons(nodes[:2]))
    assert [e.label for e in labelled] == ["", ""]
    assert "stay unlabelled" in caplog.text


def test_mock_response_the_screen_without_icons_sends_nothing(bazaar, openai_key):
    image, nodes = bazaar
    vlm = labeller('{"1": "x"}')
    h, w = image.shape[:2]
    outside = [Element(2, "Icon", Box(w + 5, h + 5, w + 50, h + 50)), Element(3, "Icon", Box(-40, -40, -5, -5))]
    vlm.label(image, [Element(1, "Text", nodes[0].bounds, text="Shop"), *outside])
    assert vlm.requests == 0 and all(not e.label for e in outside)


def test_a_missing_key_names_the_variable_and_the_setting(monkeypatch):
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    with pytest.raises(PeriguruError, match="ANTHROPIC_API_KEY.*icon_labeller.api_key_env"):
        VlmIconLabeller(model="anthropic/claude-sonnet-4-5")


def test_the_sheet_numbers_every_crop_in_its_own_cell():
    crops = [np.full((20 + k, 30, 3), 40 * k, np.uint8) for k in range(5)]
    sheet = icon_sheet(crops)
    assert sheet.ndim == 3 and sheet.shape[1] >= 3 * CELL and sheet.shape[0] >= 2 * (CELL + CAPTION)


def test_the_group_file_picks_vlm_with_its_model(openai_key):
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=["+icon_labeller=vlm", "icon_labeller.model=gpt-4o-mini"])
    assert cfg.icon_labeller.name == "vlm"
    made = get_registry().create("icon_labeller", cfg.icon_labeller)
    assert isinstance(made, VlmIconLabeller) and made.llm.model == "gpt-4o-mini"


@pytest.mark.slow
def test_mock_response_labels_show_in_the_screen_document_of_the_whole_perception(bazaar, openai_key):
    from periguru.formatters.document import render_document
    from periguru.perception.pipeline import Perception

    registry = get_registry()
    stages = {s: registry.create(s, {"name": n}) for s, n in (("detector", "uied"), ("ocr", "rapidocr"))}
    reply = "{" + ", ".join(f'"{k}": "thing {k}"' for k in range(1, 65)) + "}"
    perception = Perception(
        stages["detector"],
        stages["ocr"],
        labeller(reply),
        registry.create("clusterer", {"name": "dbscan"}),
        registry.create("sorter", {"name": "xycut"}),
    )
    screen = perception.perceive(bazaar[0])
    icons = [e for e in screen.walk() if e.cls == "Icon"]
    assert icons and all(e.label.startswith("thing ") for e in icons)
    assert 'class="Icon">thing ' in render_document(screen)
