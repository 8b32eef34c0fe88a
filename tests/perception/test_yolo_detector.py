"""The shipped yolov5 detector on screens in themes it never trained on, alone and inside the whole
perception pipeline and the CLI; a missing or broken model file gives a clear error."""

import pytest

from periguru.errors import PluginError
from periguru.evaluation.scoring import match
from periguru.evaluation.widget_truths import widget_truths
from periguru.perception.hints import HINTS
from periguru.perception.yolo import WEIGHTS, Yolov5Detector
from periguru.sim.runtime.phone import Phone

pytestmark = pytest.mark.skipif(not WEIGHTS.is_file(), reason="no trained model shipped")
HELD_OUT_SCREENS = [("headlines", "home", "sunset"), ("bazaar", "home", "slate"), ("chirp", "home", "rose")]


@pytest.fixture(scope="module")
def detector():
    return Yolov5Detector()


def test_it_finds_the_widgets_of_screens_in_held_out_themes(detector):
    hits = truths_seen = found_seen = 0
    for app, screen, theme in HELD_OUT_SCREENS:
        phone = Phone(app, theme=theme, start=screen)
        truths = [truth.box for truth in widget_truths(phone)]
        found = [e for e in detector.detect(phone.screenshot()) if e.cls not in HINTS]
        assert all(e.source == "yolov5" and e.cls != "Key" for e in found)
        hits += len(match(truths, [e.box for e in found], 0.5))
        truths_seen, found_seen = truths_seen + len(truths), found_seen + len(found)
    # two-line paragraphs are one Text in the ground truth; the detector may see two lines (OCR merges them)
    assert hits / truths_seen >= 0.85 and hits / found_seen >= 0.85, (hits, truths_seen, found_seen)


@pytest.mark.slow
def test_the_pipeline_built_on_it_reads_lists_and_sees_the_keyboard(yolo_perception):
    perception = yolo_perception
    phone = Phone("messages", theme="grape-dark", start="contacts")
    screen = perception.perceive(phone.screenshot())
    assert any(e.cls == "List" and len(e.children) >= 3 for e in screen.walk())
    field = next(n for n in phone.nodes() if n.vins == "EditText")
    phone.tap(field.bounds.center.x, field.bounds.center.y)
    screen = perception.perceive(phone.screenshot())
    assert screen.keyboard is not None and screen.keyboard.box.iou(phone.layout().keyboard) > 0.8


def test_a_missing_or_broken_model_file_says_what_to_do(tmp_path):
    with pytest.raises(PluginError, match="no model file at .*periguru.training.yolo"):
        Yolov5Detector(model=str(tmp_path / "absent.onnx"))
    broken = tmp_path / "broken.onnx"
    broken.write_bytes(b"not a model")
    with pytest.raises(PluginError, match="cannot load the model"):
        Yolov5Detector(model=str(broken))
    with pytest.raises(PluginError, match="confidence"):
        Yolov5Detector(confidence=1.5)
