"""The yolov5 trainer's parts on real simulated screens: labels, anchors, target assignment, a short
real training run whose loss falls, and its ONNX export loaded by the detector plugin."""

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch", reason="training needs the [train] extra")

from periguru.perception.yolo import Yolov5Detector  # noqa: E402
from periguru.perception.yolo.classes import CLASSES  # noqa: E402
from periguru.sim.runtime.phone import Phone  # noqa: E402
from periguru.training.yolo import __main__ as trainer  # noqa: E402
from periguru.training.yolo.anchors import best_possible_recall, fit_anchors  # noqa: E402
from periguru.training.yolo.data import samples  # noqa: E402
from periguru.training.yolo.loss import YoloLoss  # noqa: E402

SIZE = (160, 352)


@pytest.fixture(scope="module")
def few():
    return list(samples(8, seed=3, input_size=SIZE))


@pytest.mark.slow
def test_training_screens_carry_the_visible_widgets_in_letterboxed_pixels(few):
    assert len(few) == 8 and {s.name.split("/")[0] for s in few} == {"app", "generated"}
    for s in few:
        assert s.image.shape == (SIZE[1], SIZE[0], 3) and s.image.dtype == np.uint8
        assert len(s.labels) >= 5
        assert (s.labels[:, 1:] >= -0.5).all() and (s.labels[:, [1, 3]] <= SIZE[0] + 0.5).all()
        assert (s.labels[:, 3] > s.labels[:, 1]).all() and (s.labels[:, 4] > s.labels[:, 2]).all()
    names = {CLASSES[int(c)] for s in few for c in s.labels[:, 0]}
    assert {"Text", "Icon"} <= names


@pytest.mark.slow
def test_the_same_seed_draws_the_same_screens(few):
    again = list(samples(2, seed=3, input_size=SIZE))
    assert np.array_equal(again[0].image, few[0].image) and np.array_equal(again[1].labels, few[1].labels)


def test_status_bar_and_keyboard_keys_are_labelled():
    from periguru.training.yolo.data import labels_of

    phone = Phone("messages", theme="dark", start="contacts")
    field = next(n for n in phone.nodes() if n.vins == "EditText")
    phone.tap(field.bounds.center.x, field.bounds.center.y)
    labels = labels_of(phone, 1.0)
    keys = labels[labels[:, 0] == CLASSES.index("Key")]
    assert len(keys) >= 26
    assert ((labels[:, 2] < 30) & (labels[:, 0] == CLASSES.index("Icon"))).any()  # status bar icons


def test_anchors_reach_almost_every_box(few):
    wh = np.concatenate([s.labels[:, 3:5] - s.labels[:, 1:3] for s in few])
    anchors = fit_anchors(wh, seed=0)
    assert anchors.shape == (3, 3, 2)
    areas = anchors.reshape(-1, 2).prod(1)
    assert (np.diff(areas) >= 0).all()
    assert best_possible_recall(wh, anchors) >= 0.98


def test_a_box_is_learnt_at_its_own_cell_and_by_anchors_of_its_shape():
    anchors = torch.tensor(
        [[[8, 8], [40, 10], [10, 40]], [[30, 30], [60, 20], [20, 60]], [[90, 90], [200, 40], [40, 200]]],
        dtype=torch.float32,
    )
    loss = YoloLoss(anchors, len(CLASSES))
    target = torch.tensor([[0, 0, 52.0, 20.0, 40.0, 10.0]])  # a wide box centred in cell (6, 2) at stride 8
    image, anchor, gj, gi, tbox, tcls = loss._assigned(target, 0, 8, 44, 20)
    assert set(anchor.tolist()) == {1} and (image == 0).all() and (tcls == 0).all()
    assert (6, 2) in set(zip(gi.tolist(), gj.tolist()))
    assert torch.allclose(tbox[0, 2:], torch.tensor([5.0, 1.25]))
    assert len(loss._assigned(target, 2, 32, 11, 5)[0]) == 0  # far from every stride-32 anchor


@pytest.mark.slow
def test_a_short_training_run_lowers_the_loss_and_exports_a_model_the_plugin_runs(tmp_path, few):
    out = tmp_path / "weights"
    code = trainer.main(
        [
            "--images",
            "16",
            "--val",
            "4",
            "--epochs",
            "3",
            "--batch",
            "8",
            "--lr",
            "0.01",
            "--input",
            str(SIZE[0]),
            str(SIZE[1]),
            "--widths",
            "8",
            "8",
            "16",
            "16",
            "32",
            "--seed",
            "1",
            "--jitter",
            "0",  # six steps of warm-up: the content's jitter would outweigh what they learn
            "--out",
            str(out),
        ]
    )
    assert code == 0
    report = json.loads((out / "metrics.json").read_text())
    losses = [h["box"] + h["obj"] + h["cls"] for h in report["history"]]
    assert losses[-1] < losses[0]
    assert report["seed"] == 1 and report["classes"] == list(CLASSES) and "--images 16" in report["command"]
    note = (out / "TRAINING.md").read_text()
    assert report["command"] in note and f"F1 {report['best']['f1_50']:.3f}" in note
    detector = Yolov5Detector(model=str(out / "gui-yolov5.onnx"), confidence=0.01)
    assert detector.input_size == SIZE
    image = Phone("headlines", theme="ocean").screenshot()
    found = detector.detect(image)
    assert all(
        0 <= e.box.x0 <= e.box.x1 <= image.shape[1] and 0 <= e.box.y0 <= e.box.y1 <= image.shape[0] for e in found
    )
    assert {e.cls for e in found} <= set(CLASSES) - {"Key"} | {"TextButton"}


def test_bad_training_arguments_are_refused_before_any_work(capsys):
    with pytest.raises(SystemExit):
        trainer.main(["--input", "100", "200"])
    assert "multiples of 32" in capsys.readouterr().err
