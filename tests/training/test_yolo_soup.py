"""Mixing two exports of one network: the ends of the mix are the two models, the middle averages
every weight, and a model of another layout is refused by name."""

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch", reason="training needs the [train] extra")
onnx = pytest.importorskip("onnx")
ort = pytest.importorskip("onnxruntime")

from onnx import numpy_helper  # noqa: E402

from periguru.perception.yolo.classes import CLASSES  # noqa: E402
from periguru.training.yolo import soup  # noqa: E402
from periguru.training.yolo.export import export_onnx  # noqa: E402
from periguru.training.yolo.model import Yolo  # noqa: E402

SIZE = (64, 128)
ANCHORS = np.float32([[[8, 8], [16, 8], [12, 20]], [[30, 30], [60, 20], [20, 60]], [[90, 90], [200, 40], [40, 200]]])
WIDTHS = (8, 8, 16, 16, 32)


def _export(tmp_path, name, seed, widths=WIDTHS):
    torch.manual_seed(seed)
    (tmp_path / name).mkdir()
    path = export_onnx(Yolo(len(CLASSES), ANCHORS, widths), SIZE, tmp_path / name / "gui-yolov5.onnx")
    (tmp_path / name / "metrics.json").write_text(json.dumps({"input": list(SIZE), "widths": list(widths)}))
    return path


def _run(path, x):
    return ort.InferenceSession(str(path), providers=["CPUExecutionProvider"]).run(None, {"images": x})[0]


def _weights(path):
    return {i.name: numpy_helper.to_array(i) for i in onnx.load(str(path)).graph.initializer}


def test_the_ends_of_the_mix_are_the_two_models_and_the_middle_averages(tmp_path):
    a, b = _export(tmp_path, "a", 0), _export(tmp_path, "b", 1)
    x = np.random.default_rng(0).random((1, 3, SIZE[1], SIZE[0]), dtype=np.float32)
    for weight, same_as in ((0.0, a), (1.0, b)):
        out = tmp_path / f"mix{weight}" / "gui-yolov5.onnx"
        assert soup.main([str(a), str(b), "--weight", str(weight), "--out", str(out)]) == 0
        assert np.allclose(_run(out, x), _run(same_as, x), atol=1e-4)
    half = tmp_path / "half" / "gui-yolov5.onnx"
    assert soup.main([str(a), str(b), "--weight", "0.5", "--out", str(half)]) == 0
    wa, wb, wh = _weights(a), _weights(b), _weights(half)
    assert all(np.allclose(wh[k], (wa[k] + wb[k]) / 2, atol=1e-6) for k in wa)
    settings = json.loads((half.parent / "metrics.json").read_text())
    assert settings["input"] == list(SIZE) and settings["mix"]["weight"] == 0.5


def test_a_model_of_another_layout_is_refused(tmp_path):
    a, other = _export(tmp_path, "a", 0), _export(tmp_path, "wide", 0, (8, 16, 16, 16, 32))
    with pytest.raises(ValueError, match="not the same network"):
        soup.mixed(a, other, 0.5)
