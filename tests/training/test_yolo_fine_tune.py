"""Fine-tuning from an exported model: the ONNX graph's weights loaded back give the same boxes, and a
tiny end-to-end run (varied screens, shape+colour augmentations, then a fine-tune of its own export)
writes a model the detector plugin runs."""

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch", reason="training needs the [train] extra")
ort = pytest.importorskip("onnxruntime")

from periguru.perception.yolo import Yolov5Detector  # noqa: E402
from periguru.perception.yolo.classes import CLASSES  # noqa: E402
from periguru.sim.runtime.phone import Phone  # noqa: E402
from periguru.training.yolo import __main__ as trainer  # noqa: E402
from periguru.training.yolo.export import export_onnx  # noqa: E402
from periguru.training.yolo.model import Yolo  # noqa: E402
from periguru.training.yolo.warm_start import freeze_batch_norm, load_onnx_weights  # noqa: E402

SIZE = (160, 352)
ANCHORS = np.float32([[[8, 8], [16, 8], [12, 20]], [[30, 30], [60, 20], [20, 60]], [[90, 90], [200, 40], [40, 200]]])


def test_weights_read_back_from_onnx_give_the_same_boxes(tmp_path):
    torch.manual_seed(0)
    source = Yolo(len(CLASSES), ANCHORS, (8, 8, 16, 16, 32))
    for m in source.modules():  # batch-norm statistics that are not the identity
        if isinstance(m, torch.nn.BatchNorm2d):
            m.running_mean.uniform_(-0.5, 0.5)
            m.running_var.uniform_(0.5, 2.0)
    path = export_onnx(source, SIZE, tmp_path / "m.onnx")
    copy = Yolo(len(CLASSES), ANCHORS, (8, 8, 16, 16, 32))
    load_onnx_weights(copy, path, SIZE)
    x = np.random.default_rng(0).random((1, 3, SIZE[1], SIZE[0]), dtype=np.float32)
    copy.train()
    freeze_batch_norm(copy)
    copy.decode = True
    with torch.no_grad():
        ours = copy(torch.from_numpy(x)).numpy()
    theirs = ort.InferenceSession(str(path)).run(None, {"images": x})[0]
    assert np.allclose(ours, theirs, rtol=1e-3, atol=1e-2)


def test_a_model_of_another_layout_is_refused(tmp_path):
    path = export_onnx(Yolo(len(CLASSES), ANCHORS, (8, 8, 16, 16, 32)), SIZE, tmp_path / "m.onnx")
    with pytest.raises(ValueError, match="shape"):
        load_onnx_weights(Yolo(len(CLASSES), ANCHORS, (8, 16, 16, 16, 32)), path, SIZE)


@pytest.mark.slow
def test_a_tiny_run_with_varied_screens_and_augmentations_then_a_fine_tune_of_it(tmp_path):
    first, second = tmp_path / "first", tmp_path / "second"
    common = ["--val", "4", "--batch", "8", "--seed", "1", "--threads", "1", "--varied", "0.5"]
    shape = ["--input", str(SIZE[0]), str(SIZE[1]), "--widths", "8", "8", "16", "16", "32"]
    assert (
        trainer.main(
            ["--images", "16", "--epochs", "2", "--augment", "shape+colour", "--out", str(first)] + common + shape
        )
        == 0
    )
    report = json.loads((first / "metrics.json").read_text())
    assert report["augment"] == "shape+colour" and report["varied"] == 0.5 and report["init"] is None
    init = str(first / "gui-yolov5.onnx")
    assert (
        trainer.main(
            ["--images", "8", "--epochs", "1", "--augment", "colour", "--init", init, "--out", str(second)] + common
        )
        == 0
    )
    tuned = json.loads((second / "metrics.json").read_text())
    assert tuned["init"] == init and tuned["anchors"] == report["anchors"] and tuned["input"] == list(SIZE)
    detector = Yolov5Detector(model=str(second / "gui-yolov5.onnx"), confidence=0.01)
    image = Phone("news", theme="ocean").screenshot()
    assert all(0 <= e.box.x0 <= e.box.x1 <= image.shape[1] for e in detector.detect(image))


def test_a_missing_init_model_is_refused_before_any_work(tmp_path, capsys):
    with pytest.raises(SystemExit):
        trainer.main(["--init", str(tmp_path / "none.onnx")])
    assert "no such model" in capsys.readouterr().err


def test_compare_scores_the_shipped_model_on_both_sets(capsys):
    from periguru.perception.yolo import WEIGHTS
    from periguru.training.yolo import compare

    assert compare.main([str(WEIGHTS), "--count", "2", "--augment", "shape+colour"]) == 0
    report = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    sets = report["models"][str(WEIGHTS)]
    assert {"apps_held_out_themes", "varied_unseen"} <= set(sets)  # and "real" where data/real_screens is
    assert all(0 <= s["f1_50"] <= 1 and s["truths"] > 0 for s in sets.values())


def test_compare_can_shift_the_screens_it_scores():
    from periguru.training.yolo import compare

    image = np.full((64, 32, 3), 255, np.uint8)
    image[10:20, 5:15] = 0
    labels = np.asarray([[0, 5, 10, 15, 20]], np.float32)
    moved = compare.shifted({"s": (image[None], [labels])}, 3, 5)["s"]
    assert np.allclose(moved[1][0], [[0, 8, 15, 18, 25]])
    assert (moved[0][0][15:25, 8:18] == 0).all() and (moved[0][0][:5] == 114).all()
