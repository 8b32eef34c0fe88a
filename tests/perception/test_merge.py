"""Text and widgets into one list: glyphs, misread icons, badges, check boxes, duplicates, labels."""

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perception.merge import absorb_labels, drop_duplicates, merge_text_and_widgets

SIZE = (1080, 2340)


def el(cls, x0, y0, x1, y1, text=""):
    return Element(0, cls, Box(x0, y0, x1, y1), text=text)


def test_detector_blobs_of_a_text_line_give_way_to_the_line():
    line = el("Text", 200, 300, 700, 360, "See you at noon")
    word_blobs = [el("Icon", 200, 305, 270, 355), el("Text", 280, 310, 420, 350)]
    out = merge_text_and_widgets(word_blobs, [line], SIZE)
    assert out == [line]


def test_an_icon_read_as_a_symbol_stays_an_icon():
    star = el("Icon", 950, 540, 1020, 610)
    misread = el("Text", 960, 545, 1015, 605, "★")
    out = merge_text_and_widgets([star], [misread], SIZE)
    assert [e.cls for e in out] == ["Icon"]
    lone = merge_text_and_widgets([], [el("Text", 40, 140, 120, 200, "三")], SIZE)
    assert [(e.cls, e.text) for e in lone] == [("Icon", "")]


def test_a_number_on_a_small_round_widget_is_a_badge():
    badge = el("Icon", 880, 110, 922, 152)
    out = merge_text_and_widgets([badge], [el("Text", 890, 112, 912, 150, "1")], SIZE)
    assert [(e.cls, e.text) for e in out] == [("Text", "1")]


def test_a_check_box_takes_its_label_and_a_lone_square_is_an_icon():
    box = el("CheckedTextView", 50, 1000, 98, 1048)
    label = el("Text", 130, 995, 500, 1053, "Remember me")
    out = merge_text_and_widgets([box], [label], SIZE)
    assert [(e.cls, e.text) for e in out] == [("CheckedTextView", "Remember me")]
    assert out[0].box == Box(50, 995, 500, 1053)
    alone = merge_text_and_widgets([el("CheckedTextView", 50, 1200, 98, 1248)], [], SIZE)
    assert alone[0].cls == "Icon"


def test_the_icon_a_label_starts_with_is_not_read_as_a_letter():
    icon = el("Icon", 80, 110, 140, 170)
    text = el("Text", 82, 112, 500, 168, "Q Search stories")
    out = merge_text_and_widgets([icon], [text], SIZE)
    assert "Search stories" in [e.text for e in out]


def test_duplicates_keep_the_one_that_says_more():
    plain = el("Image", 100, 100, 300, 300)
    named = el("TextButton", 101, 101, 300, 300, "Play")
    other = el("Icon", 500, 100, 560, 160)
    out = drop_duplicates([plain, named, other])
    assert named in out and other in out and plain not in out


def test_buttons_and_fields_absorb_their_labels_and_icons():
    button = el("TextButton", 40, 1000, 1040, 1105)
    label = el("Text", 480, 1025, 660, 1080, "Add to cart")
    icon = el("Icon", 400, 1030, 460, 1075)
    outside = el("Text", 40, 1200, 300, 1250, "Quantity")
    out = absorb_labels([button, label, icon, outside])
    assert out == [button, outside] and button.text == "Add to cart"
