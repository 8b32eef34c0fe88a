import numpy as np
import pytest

from periguru.actions import Cell, LongPress, Scroll, Tap
from periguru.elements import Element
from periguru.errors import BadTargetError, NoElementError
from periguru.formatters.document import DocumentFormatter
from periguru.formatters.grid import GridFormatter
from periguru.formatters.labels import LabelsFormatter
from periguru.geometry import Box, Point
from periguru.screen import Screen
from periguru.targets import ElementTargets, GridTargets


def contacts_screen():
    image = np.full((2340, 1080, 3), 250, np.uint8)
    image[300:500, 0:1080] = (200, 220, 255)
    tree = [
        Element(1, "Text", Box(40, 150, 600, 230), text="Contacts"),
        Element(2, "EditText", Box(40, 250, 1040, 330), text="Search"),
        Element(
            3,
            "List",
            Box(0, 350, 1080, 900),
            children=[
                Element(
                    4,
                    "ListItem",
                    Box(0, 350, 1080, 520),
                    children=[
                        Element(5, "Icon", Box(20, 380, 120, 480), label="call"),
                        Element(6, "Text", Box(140, 390, 800, 450), text="Alice <Smith>"),
                    ],
                ),
                Element(
                    7,
                    "ListItem",
                    Box(0, 520, 1080, 690),
                    children=[
                        Element(8, "Icon", Box(20, 550, 120, 650)),
                        Element(9, "Text", Box(140, 560, 800, 620), text="Bob"),
                    ],
                ),
            ],
        ),
        Element(10, "TextButton", Box(700, 2000, 1040, 2100), text="Add contact"),
    ]
    return Screen(image=image, width=1080, height=2340, elements=tree, order=list(range(1, 11)))


def test_document_nests_lists_like_the_paper():
    text = DocumentFormatter().render(contacts_screen(), []).screen_text
    lines = text.splitlines()
    assert lines[0] == '<p id=1 class="Text">Contacts</p>'
    assert lines[1] == '<input id=2 class="EditText" value="Search">'
    assert lines[2] == '<div id=3 class="List">'
    assert lines[3] == ' <div id=4 class="ListItem">'
    assert lines[4] == '  <p id=5 class="Icon">call</p>'
    assert lines[5] == '  <p id=6 class="Text">Alice &lt;Smith&gt;</p>'
    assert ' <div id=7 class="ListItem">' in lines
    assert lines[-1] == '<button id=10 class="TextButton">Add contact</button>'


def test_document_of_an_empty_screen_says_so():
    empty = Screen(image=None, width=1080, height=2340)
    assert "nothing" in DocumentFormatter().render(empty, []).screen_text


def test_labels_draw_the_numbers_on_the_screenshot_and_list_them():
    screen = contacts_screen()
    parts = LabelsFormatter().render(screen, [])
    assert parts.image.shape == screen.image.shape
    assert (parts.image != screen.image).any(axis=2).sum() > 1000
    assert '6: Text "Alice <Smith>"' in parts.screen_text
    assert "4: ListItem" not in parts.screen_text


def test_grid_numbers_cells_and_its_targets_turn_cells_into_points():
    screen = contacts_screen()
    parts = GridFormatter(columns=6).render(screen, [])
    grid = parts.targets
    assert grid == GridTargets(rows=13, columns=6, width=1080, height=2340) and grid.cells == 78
    assert "13 rows and 6 columns" in parts.screen_text and parts.image is not None
    assert grid.resolve(Tap(1), screen) == Tap(Point(90, 90))
    assert grid.resolve(Tap(Cell(8, "top-left")), screen) == Tap(Point(180 + 45, 180 + 45))
    assert grid.resolve(LongPress(Cell(78, "bottom-right")), screen).target == Point(1080 - 45, 2340 - 45)
    assert grid.resolve(Scroll("down"), screen) == Scroll("down")
    assert grid.box_of(8) == Box(180, 180, 360, 360)
    with pytest.raises(BadTargetError, match="no grid cell 79"):
        grid.resolve(Tap(79), screen)
    with pytest.raises(NoElementError, match="no element 99"):
        grid.resolve(Scroll("down", 99), screen)  # a scroll's target is an element, even on the grid


def test_element_formatters_address_the_screens_elements():
    screen = contacts_screen()
    for formatter in (DocumentFormatter(), LabelsFormatter()):
        targets = formatter.render(screen, []).targets
        assert targets == ElementTargets()
        assert targets.resolve(Tap(6), screen) == Tap(6)
        with pytest.raises(NoElementError, match=r"no element 99 on this screen \(ids on this screen run from 1 to"):
            targets.resolve(Tap(99), screen)
