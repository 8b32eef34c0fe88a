"""The yolov5 detector's box refinement on the simulated phone's own rendered screens (tuning themes
only): boxes a few pixels off are moved back onto the widgets' true bounds, the detector's boxes
get tighter without losing a match, and a picture without evidence leaves boxes alone."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from periguru.elements import Element
from periguru.evaluation.scoring import match
from periguru.evaluation.widget_truths import widget_truths
from periguru.geometry import Box
from periguru.perception.yolo import WEIGHTS
from periguru.perception.yolo.refine import refined
from periguru.plugins import get_registry
from periguru.sim.runtime.phone import Phone

SCREENS = [("messages", "home", "ocean"), ("bazaar", "home", "light"), ("headlines", "settings", "dark")]


@pytest.fixture(scope="module")
def screens():
    out = []
    for app, screen, theme in SCREENS:
        phone = Phone(app, theme=theme, size=(1080, 2340), seed=0, start=screen)
        out.append((phone.screenshot(), widget_truths(phone)))
    return out


def _moved(box: Box, rng: np.random.Generator, most: float) -> Box:
    dx0, dy0, dx1, dy1 = rng.uniform(-most, most, 4)
    return Box(box.x0 + dx0, box.y0 + dy0, box.x1 + dx1, box.y1 + dy1)


def _tight_share(image, truths, classes, most: float, seed: int = 0) -> tuple[float, float]:
    """The share of `classes` truths at IoU >= 0.95 when boxed `most` px off, before and after refining."""
    rng = np.random.default_rng(seed)
    chosen = [t for t in truths if t.cls in classes]
    off = [Element(0, t.cls, _moved(t.box, rng, most)) for t in truths]
    after = refined(image, off)
    pairs = [(t.box, o.box, a.box) for t, o, a in zip(truths, off, after) if t.cls in classes]
    assert len(pairs) == len(chosen)
    before_share = np.mean([t.iou(o) >= 0.95 for t, o, _ in pairs])
    after_share = np.mean([t.iou(a) >= 0.95 for t, _, a in pairs])
    return float(before_share), float(after_share)


def test_text_lines_a_few_pixels_off_go_back_onto_their_line_boxes(screens):
    shares = [_tight_share(image, truths, {"Text"}, 3.0) for image, truths in screens]
    assert all(after > before + 0.3 for before, after in shares), shares
    assert np.mean([after for _, after in shares]) >= 0.75, shares


def test_icons_a_pixel_or_two_off_are_centred_on_their_glyphs(screens):
    shares = [_tight_share(image, truths, {"Icon"}, 1.5) for image, truths in screens]
    assert all(after > before for before, after in shares), shares
    assert np.mean([after for _, after in shares]) >= 0.8, shares


def test_pictures_and_buttons_snap_to_their_frames(screens):
    shares = [_tight_share(image, truths, {"Image", "TextButton", "Switch"}, 3.0) for image, truths in screens]
    before, after = np.mean(shares, axis=0)
    assert after >= 0.6 and after > before + 0.3, shares


def test_a_blank_picture_leaves_every_box_where_it_was():
    image = np.full((2340, 1080, 3), 240, np.uint8)
    elements = [
        Element(0, cls, Box(100.4, 200.2 + 90 * k, 400.7, 253.9 + 90 * k))
        for k, cls in enumerate(["Text", "Icon", "Image"])
    ]
    assert [e.box for e in refined(image, elements)] == [e.box for e in elements]


def test_a_box_is_never_moved_far_from_the_model(screens):
    image, truths = screens[0]
    rng = np.random.default_rng(1)
    off = [Element(0, t.cls, _moved(t.box, rng, 4.0)) for t in truths]
    for before, after in zip(off, refined(image, off)):
        a, b = before.box, after.box
        assert max(abs(a.x0 - b.x0), abs(a.y0 - b.y0), abs(a.x1 - b.x1), abs(a.y1 - b.y1)) <= max(12, 0.3 * a.height)


@pytest.mark.skipif(not WEIGHTS.is_file(), reason="no trained model shipped")
def test_the_detector_refines_by_default_and_its_boxes_get_tighter(screens):
    registry = get_registry()
    plain = registry.create("detector", {"name": "yolov5", "refine": False})
    refining = registry.create("detector", {"name": "yolov5"})
    tight = {False: 0, True: 0}
    loose = {False: 0, True: 0}
    for image, truths in screens:
        boxes = [t.box for t in truths]
        for refine, detector in ((False, plain), (True, refining)):
            found = [e.box for e in detector.detect(image)]
            tight[refine] += len(match(boxes, found, 0.95))
            loose[refine] += len(match(boxes, found, 0.5))
    assert loose[True] >= loose[False]
    assert tight[True] >= 1.5 * tight[False], tight


@pytest.mark.skipif(not WEIGHTS.is_file(), reason="no trained model shipped")
def test_the_detector_benchmark_scores_each_row_refined_and_unrefined():
    root = Path(__file__).resolve().parents[2]
    done = subprocess.run(
        [
            sys.executable,
            str(root / "benchmarks" / "detector.py"),
            "--screens",
            "sim",
            "--limit",
            "2",
            "--refine",
            "both",
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["rows"] == ["yolov5", "yolov5 unrefined"]
    assert result["refined"] == {"yolov5": True, "yolov5 unrefined": False}
    refined_scores, plain = result["yolov5"], result["yolov5 unrefined"]
    assert refined_scores["0.5"]["f1"] >= plain["0.5"]["f1"] - 0.01
    assert refined_scores["0.95"]["f1"] > plain["0.95"]["f1"]


def test_an_rgba_picture_refines_as_its_rgb_and_a_grey_one_is_left_alone(screens):
    image, truths = screens[0]
    rng = np.random.default_rng(2)
    off = [Element(0, t.cls, _moved(t.box, rng, 3.0)) for t in truths]
    rgba = np.dstack([image, np.full(image.shape[:2], 255, np.uint8)])
    assert [e.box for e in refined(rgba, off)] == [e.box for e in refined(image, off)]
    assert [e.box for e in refined(image[..., 0], off)] == [e.box for e in off]
