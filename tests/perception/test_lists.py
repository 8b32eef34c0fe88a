"""DBSCAN list grouping: rows, grids, votes, and no lists where nothing repeats."""

import numpy as np
import pytest
from PIL import Image

from periguru.elements import Element
from periguru.evaluation.scoring import match
from periguru.geometry import Box
from periguru.perception.dbscan_lists import DbscanClusterer
from periguru.perception.hierarchy import build_tree

SIZE = (1080, 2340)


def el(cls, x0, y0, x1, y1, text=""):
    return Element(0, cls, Box(x0, y0, x1, y1), text=text)


def rows(n=5, top=300, pitch=200):
    out = []
    for i in range(n):
        y = top + i * pitch
        out += [
            el("Icon", 48, y + 40, 168, y + 160),
            el("Text", 210, y + 40, 520, y + 100, f"Name {i}"),
            el("Text", 210, y + 110, 490, y + 160, f"Note {i}"),
            el("Icon", 950, y + 70, 1030, y + 130),
        ]
    return out


def lists_of(elements, size=SIZE):
    grouped = DbscanClusterer().group(elements, size)
    roots = build_tree(grouped)
    return [r for r in roots if r.cls == "List"]


def test_rows_of_icon_name_note_star_are_one_list_of_items():
    elements = rows()
    (lst,) = lists_of(elements)
    assert len(lst.children) == 5
    for item in lst.children:
        assert item.cls == "ListItem" and len(item.children) == 4
        assert item.box.x0 == 0 and item.box.x1 == 1080  # rows of a list span the screen
    texts = [[c.text for c in item.children if c.text] for item in lst.children]
    assert texts[2] == ["Name 2", "Note 2"]


def test_a_column_votes_its_class_onto_a_misread_member():
    elements = rows()
    elements[4].cls = "Image"  # the second avatar, misclassified
    lists_of(elements)
    assert elements[4].cls == "Icon"


@pytest.mark.slow
def test_a_painted_list_is_found_at_any_resolution(perception, painted):
    for factor in (1.0, 0.5):
        size = (round(1080 * factor), round(2340 * factor))
        image = np.asarray(Image.fromarray(painted.image).resize(size))
        screen = perception.perceive(image)
        items = [e.box.scaled(1 / factor) for e in screen.walk() if e.cls == "ListItem"]
        assert len(match(painted.list_items, items, 0.5)) == len(painted.list_items), factor


def test_a_grid_of_cards_has_one_item_per_cell():
    elements = []
    for row in range(2):
        for col in range(3):
            x, y = 42 + col * 342, 700 + row * 250
            elements += [
                el("Block", x, y, x + 311, y + 221),
                el("Icon", x + 20, y + 30, x + 100, y + 110),
                el("Text", x + 20, y + 150, x + 200, y + 200, f"Category {row}{col}"),
            ]
    (lst,) = lists_of(elements)
    assert len(lst.children) == 6
    cells = sorted(lst.children, key=lambda e: (e.box.y0, e.box.x0))
    assert cells[4].box == Box(384, 950, 695, 1171)  # the card itself is the item
    assert [c.cls for c in cells[4].children] == ["Icon", "Text"] or sorted(c.cls for c in cells[4].children) == [
        "Icon",
        "Text",
    ]


def test_texts_that_merely_share_an_edge_are_no_list():
    heights = [60, 45, 80, 50, 40]
    elements, y = [], 300
    for i, h in enumerate(heights):  # a title, a paragraph, a heading ... at uneven gaps
        elements.append(el("Text", 42, y, 600, y + h, f"text {i}"))
        y += h + 30 + 40 * (i % 2)
    assert lists_of(elements) == []


def test_a_row_of_story_avatars_is_a_horizontal_list():
    elements = []
    for i in range(5):
        x = 42 + i * 220
        elements += [el("Image", x + 10, 250, x + 178, 418), el("Text", x + 20, 436, x + 170, 478, f"user{i}")]
    (lst,) = lists_of(elements)
    assert len(lst.children) == 5
    assert all(len(item.children) == 2 for item in lst.children)


def test_the_none_clusterer_leaves_elements_alone():
    from periguru.plugins import get_registry

    elements = rows()
    assert get_registry().create("clusterer", {"name": "none"}).group(list(elements), SIZE) == elements
