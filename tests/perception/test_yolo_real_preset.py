"""`+detector=yolov5-real` picks the fine-tune for real screens shipped beside the default model,
and it still finds the widgets of a simulated screen in a theme it never trained on."""

from hydra import compose, initialize_config_module

from periguru.evaluation.scoring import match
from periguru.evaluation.widget_truths import widget_truths
from periguru.perception.hints import HINTS
from periguru.perception.yolo import WEIGHTS, Yolov5Detector
from periguru.plugins import get_registry
from periguru.sim.runtime.phone import Phone

REAL_WEIGHTS = WEIGHTS.parent / "gui-yolov5-real.onnx"


def test_the_preset_composes_to_the_shipped_real_screen_model():
    with initialize_config_module(version_base="1.3", config_module="periguru.conf"):
        cfg = compose(config_name="periguru", overrides=["+detector=yolov5-real"])
    assert cfg.detector.name == "yolov5" and cfg.detector.model == REAL_WEIGHTS.name
    detector = get_registry().create("detector", dict(cfg.detector))
    assert isinstance(detector, Yolov5Detector)
    assert detector.session is not None and REAL_WEIGHTS.is_file()


def test_the_real_screen_model_finds_a_held_out_screens_widgets():
    detector = Yolov5Detector(model=REAL_WEIGHTS.name)
    phone = Phone("headlines", theme="sunset", start="home")
    truths = [truth.box for truth in widget_truths(phone)]
    found = [e.box for e in detector.detect(phone.screenshot()) if e.cls not in HINTS]
    hits = len(match(truths, found, 0.5))
    assert hits / len(truths) >= 0.8 and hits / len(found) >= 0.8, (hits, len(truths), len(found))
