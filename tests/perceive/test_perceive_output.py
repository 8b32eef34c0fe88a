"""What `periguru perceive` prints and names, on a screen built by hand: one line per element with
children indented, JSON-ready boxes, distinct output names for pictures of the same name."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perceive import Stems, is_override
from periguru.perceive_output import CLASS_COLOURS, class_colour, element_lines, screen_record
from periguru.screen import Screen


def screen() -> Screen:
    button = Element(3, "TextButton", Box(10.4, 20.6, 200, 80), text="Sign in")
    card = Element(2, "ListItem", Box(0, 0, 300, 100), children=[button])
    icon = Element(4, "Icon", Box(250, 10, 290, 50), label="search")
    lst = Element(1, "List", Box(0, 0, 300, 400), children=[card])
    return Screen(np.zeros((400, 300, 3), np.uint8), 300, 400, [lst, icon], [1, 2, 3, 4], {"ocr": 12.345})


def test_one_line_per_element_children_indented_content_quoted():
    assert element_lines(screen()).splitlines() == [
        "  1 List            0,0,300,400",
        "    2 ListItem        0,0,300,100",
        '      3 TextButton      10,21,200,80  "Sign in"',
        '  4 Icon            250,10,290,50  "search"',
    ]
    assert element_lines(Screen(None, 10, 10)) == "(nothing was recognised on the screen)"


def test_the_record_rounds_boxes_and_timings():
    record = screen_record(Path("shot.png"), screen(), "<doc>")
    assert record["elements"][0]["children"][0]["children"][0]["box"] == [10.4, 20.6, 200.0, 80.0]
    assert record["timings"] == {"ocr": 12.3} and record["document"] == "<doc>" and record["image"] == "shot.png"


def test_a_class_keeps_its_colour_and_an_unknown_class_gets_a_steady_one():
    icon = Element(1, "Icon", Box(0, 0, 1, 1))
    assert class_colour(icon, 0) == class_colour(icon, 3) == CLASS_COLOURS["Icon"]
    slider = Element(2, "Slider", Box(0, 0, 1, 1))
    assert class_colour(slider, 0) == class_colour(slider, 5)


def test_pictures_of_the_same_name_get_distinct_outputs():
    stem = Stems()
    assert [stem(Path(p)) for p in ("a/shot.png", "b/shot.jpg", "c/other.png", "d/shot.png")] == [
        "shot",
        "shot-2",
        "other",
        "shot-3",
    ]


def test_overrides_are_told_from_pictures(tmp_path):
    odd = tmp_path / "a=b.png"
    odd.write_bytes(b"")
    assert is_override("+detector=yolov5") and is_override("detector.model=x.onnx") and is_override("~privacy")
    assert not is_override(str(odd)) and not is_override("shot.png")
