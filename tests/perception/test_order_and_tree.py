"""Reading order (recursive XY-cut, rows) and the IoA hierarchy, on boxes and on a painted screen."""

import pytest

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perception.hierarchy import build_tree
from periguru.perception.sorters import RowsSorter, XyCutSorter, rows_order
from periguru.perception.xycut import xy_cut_order


def el(cls, x0, y0, x1, y1, text=""):
    return Element(0, cls, Box(x0, y0, x1, y1), text=text)


def test_xy_cut_reads_a_row_with_a_two_line_column_like_a_person():
    # icon | title over subtitle | star, then a full-width button below
    boxes = [
        Box(0, 0, 100, 100),
        Box(120, 0, 600, 40),
        Box(120, 55, 500, 95),
        Box(900, 20, 960, 80),
        Box(0, 200, 1000, 260),
    ]
    assert xy_cut_order(boxes) == [0, 1, 2, 3, 4]
    assert rows_order(boxes) == [0, 1, 2, 3, 4]


def test_xy_cut_cuts_rows_first_and_columns_where_rows_interleave():
    grid = [Box(600, 0, 1000, 50), Box(0, 0, 400, 50), Box(0, 100, 400, 150), Box(600, 100, 1000, 150)]
    assert xy_cut_order(grid) == [1, 0, 2, 3]  # a grid reads row by row
    left = [Box(0, 0, 400, 120), Box(0, 110, 400, 230), Box(0, 220, 400, 340)]
    right = [Box(600, 50, 1000, 170), Box(600, 160, 1000, 280)]
    assert xy_cut_order(right + left) == [2, 3, 4, 0, 1]  # staggered columns: one after the other
    assert rows_order(right + left) == [2, 0, 3, 1, 4]


def test_xy_cut_survives_overlaps_and_empty_input():
    assert xy_cut_order([]) == []
    boxes = [Box(0, 0, 100, 100), Box(50, 50, 150, 150), Box(10, 10, 20, 20)]
    assert sorted(xy_cut_order(boxes)) == [0, 1, 2]


def test_children_nest_in_the_smallest_container_holding_most_of_them():
    item = el("ListItem", 0, 0, 1000, 200)
    lst = el("List", 0, 0, 1000, 600)
    button = el("TextButton", 600, 50, 900, 150, "SEND")
    icon_in_button = el("Icon", 610, 60, 660, 140)
    outside = el("Text", 0, 700, 100, 750, "below")
    straddling = el("Text", 900, 500, 1100, 650)  # less than 0.8 of it inside the list
    roots = build_tree([icon_in_button, outside, button, item, lst, straddling])
    assert set(map(id, roots)) == {id(lst), id(outside), id(straddling)}
    assert lst.children == [item] and item.children == [button] and button.children == [icon_in_button]


def test_equal_boxes_nest_by_kind_and_icons_hold_nothing():
    item = el("ListItem", 0, 0, 100, 100)
    lst = el("List", 0, 0, 100, 100)
    icon = el("Icon", 0, 0, 100, 100)
    text = el("Text", 10, 10, 90, 90, "hi")
    roots = build_tree([icon, text, item, lst])
    assert roots == [lst] and lst.children == [item]
    assert {id(c) for c in item.children} == {id(icon), id(text)} and icon.children == []


@pytest.mark.slow
def test_sorters_arrange_a_perceived_screen_consistently(perception, painted):
    screen = perception.perceive(painted.image)
    flat = list(screen.walk())
    for sorter in (XyCutSorter(), RowsSorter()):
        tree = sorter.arrange([Element(e.id, e.cls, e.box, e.text) for e in flat], (1080, 2340))
        walked = [e.id for root in tree for e in root.walk()]
        assert sorted(walked) == sorted(e.id for e in flat), "every element once, in one tree"
