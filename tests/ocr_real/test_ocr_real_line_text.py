"""What a line says on real screens: an icon's glyph read at a line's end goes, a date's comma
gets its space back, a field's floating label is read before its value."""

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perception.merge import absorb_labels
from periguru.perception.ocr_boxes import clean_text


def test_an_icon_read_at_either_end_of_a_line_goes():
    assert clean_text("< Back") == "Back"
    assert clean_text("← Morning Wake-Up") == "Morning Wake-Up"
    assert clean_text("× Edit Device - InfiniLampe") == "Edit Device - InfiniLampe"
    assert clean_text("<> JPEG") == "JPEG"
    assert clean_text("Exploring random ideas .") == "Exploring random ideas"


def test_glyphs_inside_a_line_and_ellipses_stay():
    assert clean_text("2 × Wireless Earbuds") == "2 × Wireless Earbuds"
    assert clean_text("Card •••• 4242") == "Card •••• 4242"
    assert clean_text("Loading ...") == "Loading ..."
    assert clean_text("3 > 2") == "3 > 2"
    assert clean_text("<") == "<"  # nothing else to read: the merge decides what it is


def test_a_comma_between_date_and_time_gets_its_space_back():
    assert clean_text("4.8.2019,20:50") == "4.8.2019, 20:50"
    assert clean_text("Mar 28,2018") == "Mar 28, 2018"
    assert clean_text("12,000,000 views") == "12,000,000 views"
    assert clean_text("3,5 km") == "3,5 km"


def test_a_floating_label_is_read_before_the_fields_value():
    field = Element(0, "EditText", Box(46, 313, 1036, 469))
    label = Element(0, "Text", Box(90, 330, 420, 372), "Authentication Method")  # small, above
    value = Element(0, "Text", Box(90, 390, 560, 450), "Digest Authentication")
    out = absorb_labels([field, value, label])
    assert [e.text for e in out] == ["Authentication Method Digest Authentication"]
