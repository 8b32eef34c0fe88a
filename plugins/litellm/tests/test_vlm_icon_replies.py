"""Reading a multimodal model's answer for a sheet of numbered icons."""

from periguru_litellm.icon_replies import parse_icon_labels


def test_a_json_object_in_a_code_fence_after_prose():
    text = 'Sure!\n```json\n{"1": "Search", "2": "shopping_cart", "3": "Unknown", "9": "menu"}\n```'
    assert parse_icon_labels(text, 3) == {1: "search", 2: "shopping cart", 3: ""}


def test_numbered_lines():
    assert parse_icon_labels('1: back\n2. "more options"\n3) ?', 3) == {1: "back", 2: "more options", 3: ""}


def test_a_sentence_for_a_label_counts_as_unsure():
    long = "this looks like it could be some kind of a settings gear or maybe a sun"
    assert parse_icon_labels(f'{{"1": "{long}"}}', 1) == {1: ""}


def test_nothing_numbered_does_not_parse():
    assert parse_icon_labels("I cannot see any icons.", 2) is None
    assert parse_icon_labels('{"a": "search"}', 2) is None
    assert parse_icon_labels("", 2) is None
