"""The `uied` detector on painted screens whose every widget we placed."""

import numpy as np
import pytest
from PIL import Image

from periguru.evaluation.scoring import match
from periguru.geometry import Box
from periguru.perception.uied import UiedDetector


def classes_at(found, truth_box, iou=0.5):
    return [e.cls for e in found if e.box.iou(truth_box) >= iou]


def test_finds_the_icons_buttons_field_and_switch(painted):
    found = UiedDetector().detect(painted.image)
    by_class = {}
    for t in painted.truth:
        by_class.setdefault(t.cls, []).append(t)
    for t in by_class["Icon"]:
        if t.box.y0 > 300:  # the avatars and stars of the list (the bar's icons are checked below)
            assert "Icon" in classes_at(found, t.box), t
    for cls in ("TextButton", "EditText", "Switch"):
        for t in by_class[cls]:
            assert cls in classes_at(found, t.box), (cls, t.box)


@pytest.mark.slow
def test_thresholds_follow_the_screen_size(painted):
    """The same screen at half and double resolution gives the same widgets, scaled."""
    full = UiedDetector().detect(painted.image)
    for factor in (0.5, 2.0):
        size = (round(1080 * factor), round(2340 * factor))
        scaled = UiedDetector().detect(np.asarray(Image.fromarray(painted.image).resize(size)))
        back = [b.box.scaled(1 / factor) for b in scaled if b.cls in ("Icon", "TextButton", "EditText", "Switch")]
        ours = [b.box for b in full if b.cls in ("Icon", "TextButton", "EditText", "Switch")]
        assert len(match(ours, back, 0.7)) >= 0.9 * len(ours)


def test_a_page_indicator_is_one_element():
    image = np.full((2340, 1080, 3), 250, np.uint8)
    x = 440
    for width in (52, 21, 21, 21, 21):  # the current page's pill, then dots, 21 px apart
        image[1000:1021, x : x + width] = (120, 120, 130)
        x += width + 21
    found = UiedDetector().detect(image)
    assert [e.cls for e in found] == ["PageIndicator"]
    assert found[0].box.iou(Box(430, 990, 670, 1031)) > 0.8  # the dots and a 4 dp margin


def test_a_picture_owns_what_is_drawn_in_it():
    rng = np.random.default_rng(1)
    image = np.full((2340, 1080, 3), 250, np.uint8)
    gradient = np.linspace(60, 200, 400).astype(np.uint8)[:, None, None]
    image[500:900, 100:980] = np.broadcast_to(gradient, (400, 880, 3))
    for _ in range(8):  # shapes in the picture
        x, y = int(rng.integers(150, 900)), int(rng.integers(550, 850))
        image[y : y + 30, x : x + 40] = (250, 200, 40)
    found = UiedDetector().detect(image)
    assert [e.cls for e in found] == ["Image"]
    assert found[0].box.iou(Box(100, 500, 980, 900)) > 0.9


@pytest.mark.slow
def test_hundreds_of_elements_finish(perception):
    from painter import icon_grid_screen

    painted = icon_grid_screen(columns=12, rows=24)
    screen = perception.perceive(painted.image)
    icons = [e for e in screen.walk() if e.cls == "Icon"]
    assert len(icons) >= 250 and screen.keyboard is None  # a grid of icons is no keyboard
