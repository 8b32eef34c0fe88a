"""Lines of text on real screenshots: a paragraph wraps, a title and its subtitle do not, table
cells stay cells, and lines set close keep their own ink. Drawn with a system font."""

import numpy as np
import pytest
from drawn_text import Page
from PIL import Image

from periguru.geometry import Box
from periguru.perception.ocr_boxes import tighten_to_ink
from periguru.perception.text_boxes import text_elements
from periguru.perception.text_wrap import room_beside


def texts(page: Page) -> list[str]:
    found = text_elements(page.array(), page.detector_words(), line_gap=0.6)
    return sorted(e.text for e in found)


def test_lines_set_close_keep_their_own_ink():
    page = Page()
    inks = page.wrapped(
        60, 100, "Manage the app permissions by temporarily disabling or reverting them, typography", 900, leading=1.2
    )
    image = page.array()
    for (_, ink), word in zip(page.lines, page.detector_words(loose=0.7)):
        assert word.box.y0 < ink.y0 - 10 and word.box.y1 > ink.y1 + 10  # it takes in the next lines' strokes
        tight = tighten_to_ink(image, word.box)
        assert tight.y0 == pytest.approx(ink.y0, abs=3) and tight.y1 == pytest.approx(ink.y1, abs=3)
    assert len(inks) >= 2


def test_a_wrapped_paragraph_is_one_text():
    page = Page()
    sentence = "I will be in your neighbourhood doing errands and was hoping to catch you for a coffee this Saturday"
    page.wrapped(60, 100, sentence, 960)
    assert len(page.lines) >= 3
    assert texts(page) == [sentence]


def test_a_title_and_its_subtitle_are_two_texts():
    page = Page()
    page.block(Box(40, 90, 160, 250), (200, 120, 60))  # the cover picture on the left
    page.text(180, 110, "Say Hello To Jack", 40)
    page.text(180, 166, "Ch. 1 - 1:57 AM", 40, colour=(60, 60, 60))
    page.block(Box(960, 140, 1010, 190), (40, 40, 40))  # an icon on the right
    assert texts(page) == ["Ch. 1 - 1:57 AM", "Say Hello To Jack"]


def test_cells_of_a_table_stay_apart():
    page = Page()
    for column, (time, name) in enumerate([("5:11 AM", "Rise"), ("12:50 PM", "Noon"), ("8:29 PM", "Set")]):
        page.text(150 + 270 * column, 100, time, 34)
        page.text(150 + 270 * column, 146, name, 34)
    assert texts(page) == sorted(["5:11 AM", "12:50 PM", "8:29 PM", "Rise", "Noon", "Set"])


def test_rows_of_labels_and_values_stay_apart():
    page = Page()
    for row in range(4):
        page.text(30, 100 + 40 * row, f"LEVEL {row + 1}", 26)
        page.block(Box(150, 104 + 40 * row, 800, 120 + 40 * row), (230, 110, 80))  # a progress bar
        page.text(900, 100 + 40 * row, f"{row + 2}/5", 26)
    assert texts(page) == sorted([f"LEVEL {r + 1}" for r in range(4)] + [f"{r + 2}/5" for r in range(4)])


def test_two_columns_of_wrapped_names_wrap_each():
    page = Page()
    left = page.wrapped(60, 100, "Kids' Headphones, Volume Limited", 440)
    right = page.wrapped(580, 100, "Over-Ear Headphones, Noise Cancelling", 440)
    assert len(left) >= 2 and len(right) >= 2
    assert texts(page) == ["Kids' Headphones, Volume Limited", "Over-Ear Headphones, Noise Cancelling"]


def test_a_gradient_behind_a_line_is_no_obstacle_but_an_edge_is():
    page = Page()
    ramp = np.linspace(20, 90, page.width).astype(np.uint8)  # a dark editor's background, shading across
    page.image = Image.fromarray(np.stack([np.tile(ramp, (page.height, 1))] * 3, axis=2))
    ink = page.text(40, 100, "uniform int pointerCount;", 30, colour=(230, 230, 230))
    assert room_beside(page.array(), ink)[1] == page.width
    page.block(Box(800, 80, 1000, 160), (200, 200, 210))
    assert room_beside(page.array(), ink)[1] == pytest.approx(800, abs=3)
