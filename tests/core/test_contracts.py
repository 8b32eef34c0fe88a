import json

import numpy as np
import pytest

from periguru.actions import Scroll, Tap, Text
from periguru.elements import Element
from periguru.episode import Episode, Outcome, Step, Usage
from periguru.geometry import Box, Point
from periguru.screen import Screen


def test_box_overlap_measures():
    a, b = Box(0, 0, 10, 10), Box(5, 0, 15, 10)
    assert a.intersection(b) == 50
    assert a.iou(b) == pytest.approx(50 / 150)
    assert Box(0, 0, 100, 100).ioa(Box(10, 10, 20, 20)) == 1.0
    assert Box(10, 10, 20, 20).ioa(Box(0, 0, 100, 100)) == pytest.approx(0.01)
    assert a.iou(Box(20, 20, 30, 30)) == 0
    assert a.center == Point(5, 5)
    assert Box(0, 0, 10, 10).distance_to(Point(13, 14)) == pytest.approx(5)


def test_box_rejects_corners_out_of_order():
    with pytest.raises(ValueError, match="out of order"):
        Box(10, 0, 0, 10)


def _tree():
    item = Element(
        4,
        "ListItem",
        Box(0, 100, 1080, 300),
        children=[
            Element(5, "Icon", Box(20, 120, 120, 220), label="call", score=0.9, source="uied"),
            Element(6, "Text", Box(140, 130, 900, 180), text="Alice"),
        ],
    )
    return [Element(3, "List", Box(0, 100, 1080, 900), children=[item])]


def test_screen_json_round_trip_keeps_the_tree():
    screen = Screen(
        image=None, width=1080, height=2340, elements=_tree(), order=[3, 4, 5, 6], timings={"detector": 12.5}
    )
    again = Screen.from_dict(json.loads(json.dumps(screen.to_dict())))
    assert again == screen
    assert again.find(5).label == "call"
    assert [e.id for e in again.walk()] == [3, 4, 5, 6]


def test_episode_json_round_trip():
    steps = [
        Step(
            0,
            "prompt",
            "Function: Tap(5)",
            Tap(5),
            Outcome(True, "done", Point(70, 170)),
            {"llm": 3.0},
            Usage(120, 30, 0.001),
            "step_00.png",
        ),
        Step(1, "prompt", "???", None, Outcome(False, "no function call found")),
        Step(2, "prompt", 'Text("x")', Text("x"), Outcome(False, "no keyboard on screen")),
        Step(3, "prompt", "Scroll", Scroll("down", 3), Outcome(True, "", Point(1, 2), Point(1, 0))),
    ]
    episode = Episode(
        "call Alice", "social.call", "social", steps, "step_limit", "no Finish()", False, {"llm": {"name": "heuristic"}}
    )
    assert Episode.from_dict(json.loads(json.dumps(episode.to_dict()))) == episode


def test_screen_of_image_takes_its_size():
    screen = Screen.of_image(np.zeros((50, 30, 3), np.uint8))
    assert (screen.width, screen.height) == (30, 50)
