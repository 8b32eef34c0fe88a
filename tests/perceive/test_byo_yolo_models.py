"""Bring your own model: the `yolov5` detector runs YOLOv5- and YOLOv8-format ONNX exports, reads
their input size, output layout and class names, maps VINS names to perception's classes, and says
clearly what is wrong with a file that does not fit. The models are real ONNX files made from the
shipped one by graph surgery (tests/perceive/yolo_exports.py), run on real simulated screenshots."""

from __future__ import annotations

import logging
import subprocess
import sys
from functools import lru_cache

import numpy as np
import pytest
import yaml
from PIL import Image
from yolo_exports import classifier, half_export, one_box_model, v5_with_names, v8_export

from periguru.errors import PluginError
from periguru.perception.yolo import WEIGHTS, Yolov5Detector
from periguru.perception.yolo.class_map import PERCEPTION_CLASS, normalised
from periguru.perception.yolo.classes import CLASSES
from periguru.sim.runtime.phone import Phone

pytestmark = pytest.mark.skipif(not WEIGHTS.is_file(), reason="no trained model shipped")
OWN_NAMES = dict(enumerate(CLASSES))
# VINS's names (and two it does not have) in the shipped model's slots: Image's slot is called
# BackgroundImage (kept), TextButton's Button (mapped), Key's UpperTaskBar (dropped) and Block's
# Slider (unknown).
VINS_NAMES = {
    0: "Text",
    1: "Icon",
    2: "BackgroundImage",
    3: "Button",
    4: "EditText",
    5: "Switch",
    6: "CheckedTextView",
    7: "PageIndicator",
    8: "UpperTaskBar",
    9: "Slider",
}


@lru_cache(maxsize=4)
def screenshot(app: str = "news", theme: str = "light", keyboard: bool = False):
    phone = Phone(app, theme=theme, start="contacts" if app == "messages" else None)
    if keyboard:
        field = next(n for n in phone.nodes() if n.vins == "EditText")
        phone.tap(field.bounds.center.x, field.bounds.center.y)
    return phone.screenshot()


@pytest.fixture(scope="module")
def shipped():
    return Yolov5Detector()


def found(detector, image):
    return sorted(((e.cls, *e.box.rounded()) for e in detector.detect(image)), key=str)


def assert_same_boxes(mine, theirs):
    assert len(mine) == len(theirs) > 20
    for (cls, *box), (their_cls, *their_box) in zip(mine, theirs):
        assert cls == their_cls and max(abs(a - b) for a, b in zip(box, their_box)) <= 1


@pytest.mark.parametrize(("app", "theme"), [("news", "light"), ("chirp", "rose")])
def test_a_yolov8_export_with_names_in_its_metadata_finds_the_same_boxes(tmp_path, shipped, app, theme):
    model = v8_export(tmp_path / "v8.onnx", names=OWN_NAMES)
    detector = Yolov5Detector(model=str(model))
    assert detector.format.channels_last is False and detector.format.objectness is False
    assert detector.input_size == shipped.input_size == (320, 704)
    assert_same_boxes(found(detector, screenshot(app, theme)), found(shipped, screenshot(app, theme)))


def test_names_from_a_data_yaml_as_a_list_or_a_dict(tmp_path, shipped):
    model = v8_export(tmp_path / "v8.onnx")  # no names in the metadata
    image = screenshot()
    as_list, as_dict = tmp_path / "list.yaml", tmp_path / "dict.yaml"
    as_list.write_text(yaml.safe_dump({"nc": len(CLASSES), "names": list(CLASSES)}))
    as_dict.write_text("names:\n" + "".join(f"  {i}: {name}\n" for i, name in OWN_NAMES.items()))
    for names in (as_list, as_dict):
        assert_same_boxes(found(Yolov5Detector(model=str(model), classes=str(names)), image), found(shipped, image))


def test_an_open_input_size_is_read_from_the_metadata(tmp_path, shipped):
    model = v8_export(tmp_path / "open.onnx", names=OWN_NAMES, open_input=True, imgsz="[704, 320]")
    detector = Yolov5Detector(model=str(model))
    assert detector.input_size == (320, 704)
    assert_same_boxes(found(detector, screenshot()), found(shipped, screenshot()))


def test_a_half_precision_export_is_fed_float16(tmp_path, shipped):
    detector = Yolov5Detector(model=str(half_export(tmp_path / "half.onnx")), padding="corner")
    assert detector.input_type == np.float16
    mine, theirs = found(detector, screenshot()), found(shipped, screenshot())
    assert abs(len(mine) - len(theirs)) <= 2  # float16 pixels move a score across the threshold at most
    near = lambda a, b: a[0] == b[0] and max(abs(u - v) for u, v in zip(a[1:], b[1:])) <= 2
    assert sum(any(near(m, t) for t in theirs) for m in mine) >= 0.95 * len(theirs)


def test_vins_names_are_mapped_and_an_unknown_one_is_kept_with_one_warning(tmp_path, shipped, caplog):
    model = v5_with_names(tmp_path / "vins.onnx", VINS_NAMES)
    with caplog.at_level(logging.WARNING):
        detector = Yolov5Detector(model=str(model), padding="corner", refine=False)  # as the shipped model was trained
    warnings = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == 1 and "Slider" in warnings[0] and "unknown_classes=drop" in warnings[0]
    assert detector.classes[:4] == ["Text", "Icon", "BackgroundImage", "TextButton"]
    assert detector.classes[8] is None and detector.classes[9] == "Slider"

    image = screenshot()
    theirs = {(cls, *box) for cls, *box in found(Yolov5Detector(refine=False), image)}  # refinement goes by class
    renamed = {"Block": "Slider", "Image": "BackgroundImage"}
    for cls, *box in found(detector, image):
        assert (next(k for k, v in renamed.items() if v == cls) if cls in renamed.values() else cls, *box) in theirs
    assert any(cls == "Slider" for cls, *_ in found(detector, image))

    dropping = Yolov5Detector(model=str(model), unknown_classes="drop", padding="corner")
    assert not any(cls == "Slider" for cls, *_ in found(dropping, image))


def test_a_dropped_class_takes_its_boxes_away_the_keyboard_keys(tmp_path, shipped):
    image = screenshot("messages", "light", keyboard=True)
    keys_dropped = Yolov5Detector(model=str(v5_with_names(tmp_path / "vins.onnx", VINS_NAMES)), padding="corner")
    assert len(found(shipped, image)) - len(found(keys_dropped, image)) >= 20  # the keyboard's keys


def test_an_ultralytics_export_is_padded_in_the_centre_as_ultralytics_predicts(tmp_path):
    picture = np.full((2340, 1080, 3), 200, np.uint8)
    # one box in the middle of a 640 x 640 input: the middle of the picture when padded on both sides
    ultralytics = one_box_model(tmp_path / "u.onnx", 640, (320, 320, 100, 100), stride="32")
    (box,) = [e.box for e in Yolov5Detector(model=str(ultralytics)).detect(picture)]
    assert abs(box.center.x - 540) <= 3 and abs(box.center.y - 1170) <= 3
    assert abs(box.width - 100 * 2340 / 640) <= 2
    (corner,) = [e.box for e in Yolov5Detector(model=str(ultralytics), padding="corner").detect(picture)]
    assert corner.x1 == 1080 and abs(corner.center.y - 1170) <= 3  # the same box, as if padded at the right
    other = one_box_model(tmp_path / "other.onnx", 640, (320, 320, 100, 100))  # no ultralytics metadata
    assert Yolov5Detector(model=str(other)).centred is False
    assert Yolov5Detector(model=str(other), padding="centre").centred is True
    with pytest.raises(PluginError, match="padding must be one of auto, centre, corner"):
        Yolov5Detector(padding="middle")


def test_the_mapping_table_covers_vins_and_perceptions_own_classes():
    for name in ("CheckedTextView", "Icon", "EditText", "Image", "Text", "TextButton"):
        assert PERCEPTION_CLASS[normalised(name)] == name
    for name in ("Drawer", "Modal", "BackgroundImage"):
        assert PERCEPTION_CLASS[normalised(name)] == name  # containers the document nests into
    assert PERCEPTION_CLASS[normalised("UpperTaskBar")] is None  # perception finds the toolbar itself
    assert normalised("Background Image") == normalised("background_image") == "backgroundimage"
    # the VINS paper's own names for its classes
    paper = {"Checked View": "CheckedTextView", "Input Field": "EditText", "Pop-Up Window": "Modal"}
    for name, cls in {**paper, "Sliding Menu": "Drawer", "Upper Task Bar": None}.items():
        assert PERCEPTION_CLASS[normalised(name)] == cls


def test_a_file_that_is_not_onnx_names_the_file_and_what_was_expected(tmp_path):
    text = tmp_path / "model.onnx"
    text.write_text("this is not a model")
    with pytest.raises(PluginError, match=r"model\.onnx.*expected a YOLOv5 or YOLOv8 detection model"):
        Yolov5Detector(model=str(text))


def test_a_model_with_a_wrong_output_shape_names_what_was_expected(tmp_path):
    with pytest.raises(PluginError, match=r"cls\.onnx gives an output of shape \(1, 3\); expected a YOLOv5"):
        Yolov5Detector(model=str(classifier(tmp_path / "cls.onnx")))


def test_names_that_do_not_fit_the_model_are_refused(tmp_path):
    model = v8_export(tmp_path / "v8.onnx")
    three = tmp_path / "three.yaml"
    three.write_text("names: [Text, Icon, Image]\n")
    with pytest.raises(PluginError, match=r"v8\.onnx predicts 14 values per box, which fits neither 3 classes"):
        Yolov5Detector(model=str(model), classes=str(three))
    wrong_nc = tmp_path / "nc.yaml"
    wrong_nc.write_text("nc: 4\nnames: [Text, Icon, Image]\n")
    with pytest.raises(PluginError, match=r"nc\.yaml says nc: 4 but lists 3 names"):
        Yolov5Detector(model=str(model), classes=str(wrong_nc))
    no_names = tmp_path / "empty.yaml"
    no_names.write_text("path: ../datasets\n")
    with pytest.raises(PluginError, match=r"empty\.yaml holds no `names`"):
        Yolov5Detector(model=str(model), classes=str(no_names))
    with pytest.raises(PluginError, match=r"no class-names file at .*absent\.yaml"):
        Yolov5Detector(model=str(model), classes=str(tmp_path / "absent.yaml"))
    gappy = v8_export(tmp_path / "gappy.onnx", names={0: "Text", 2: "Icon"})
    with pytest.raises(PluginError, match=r"numbers its classes \[0, 2\]"):
        Yolov5Detector(model=str(gappy))
    with pytest.raises(PluginError, match="unknown_classes must be one of keep, drop"):
        Yolov5Detector(unknown_classes="maybe")


def perceive(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "periguru.cli", "perceive", *map(str, args)],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.mark.slow
def test_the_command_runs_a_brought_model_as_the_shipped_one(tmp_path):
    Image.fromarray(screenshot()).save(tmp_path / "news.png")
    model = v8_export(tmp_path / "mine.onnx")
    names = tmp_path / "data.yaml"
    names.write_text(yaml.safe_dump({"names": list(CLASSES)}))
    shipped = perceive("news.png", "+detector=yolov5", "--format", "labels", cwd=tmp_path)
    mine = perceive(
        "news.png",
        "+detector=yolov5",
        f"detector.model={model}",
        f"detector.classes={names}",
        "--format",
        "labels",
        cwd=tmp_path,
    )
    assert shipped.returncode == mine.returncode == 0, shipped.stderr + mine.stderr
    assert mine.stdout == shipped.stdout and len(mine.stdout.splitlines()) > 20

    wrong = perceive("news.png", "+detector=yolov5", f"detector.model={names}", cwd=tmp_path)
    assert wrong.returncode == 2 and "Traceback" not in wrong.stderr
    assert "data.yaml" in wrong.stderr and "expected a YOLOv5 or YOLOv8 detection model" in wrong.stderr


def test_the_agents_command_takes_the_same_parameters(tmp_path):
    names = tmp_path / "data.yaml"
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "periguru.cli",
            "+detector=yolov5",
            "detector.model=mine.onnx",
            f"detector.classes={names}",
            "detector.unknown_classes=drop",
            "detector.padding=centre",
            "--cfg",
            "job",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    detector = yaml.safe_load(result.stdout)["detector"]
    assert detector == {
        "name": "yolov5",
        "model": "mine.onnx",
        "confidence": 0.65,
        "overlap": 0.6,
        "classes": str(names),
        "unknown_classes": "drop",
        "padding": "centre",
        "refine": True,
    }
