"""A box the detector took for a button or a field keeps what real screens show as their own
elements: a card holding a title and its value far apart is no button, and a field's dropdown
arrow or clear button, far from its label, stays an Icon."""

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perception.hints import BLOCK
from periguru.perception.merge import absorb_labels, cards_of_many


def _e(cls: str, box, text: str = "") -> Element:
    return Element(0, cls, Box(*box), text=text)


def test_a_button_holding_a_title_and_a_value_far_apart_is_a_card():
    card = _e("TextButton", (16, 40, 1064, 200))
    title, value = _e("Text", (60, 100, 420, 140), "Your current streak"), _e("Text", (880, 96, 1020, 144), "5 days")
    cards_of_many([card, title, value])
    assert card.cls == BLOCK


def test_a_button_with_one_label_and_its_icon_stays_a_button():
    button = _e("TextButton", (300, 40, 780, 160))
    icon, label = _e("Icon", (360, 76, 408, 124)), _e("Text", (430, 80, 720, 120), "Add a deck")
    cards_of_many([button, icon, label])
    assert button.cls == "TextButton"
    left = absorb_labels([button, icon, label])
    assert left == [button] and button.text == "Add a deck"


def test_a_fields_trailing_arrow_stays_its_own_icon():
    field = _e("EditText", (46, 313, 1036, 469))
    hint, value = _e("Text", (92, 332, 447, 383), "Method"), _e("Text", (95, 390, 549, 448), "Digest")
    arrow = _e("Icon", (949, 375, 987, 413))
    left = absorb_labels([field, hint, value, arrow])
    assert field in left and arrow in left and hint not in left and value not in left
    assert field.text == "Method Digest"


def test_tiles_of_a_grid_are_blocks_and_their_icons_and_labels_stand_alone():
    row = []
    for x0 in (18, 558):
        tile = _e("EditText", (x0, 684, x0 + 504, 858))
        row += [tile, _e("Icon", (x0 + 48, 742, x0 + 106, 800)), _e("Text", (x0 + 138, 745, x0 + 330, 797), "Beacons")]
    cards_of_many(row)
    assert [e.cls for e in row[::3]] == [BLOCK, BLOCK]


def test_a_lone_field_with_a_leading_icon_stays_a_field():
    field = _e("EditText", (44, 196, 868, 348))
    parts = [field, _e("Icon", (85, 247, 135, 297)), _e("Text", (170, 240, 330, 300), "Search")]
    cards_of_many(parts)
    assert field.cls == "EditText"
