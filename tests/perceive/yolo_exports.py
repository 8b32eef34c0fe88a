"""Real ONNX files in the formats users bring, made from the shipped model by graph surgery: the same
network with a YOLOv8 export's output (1, 4 + classes, N) (objectness multiplied into the class
scores, the objectness row dropped, transposed), ultralytics-style metadata, an open input size."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from periguru.perception.yolo import WEIGHTS
from periguru.perception.yolo.classes import CLASSES

onnx = pytest.importorskip("onnx", reason="building ONNX test models needs onnx: bash scripts/setup.sh --train")
from onnx import TensorProto, helper, numpy_helper  # noqa: E402


def _const(graph, name: str, values) -> str:
    graph.initializer.append(numpy_helper.from_array(np.asarray(values, dtype=np.int64), name))
    return name


def with_metadata(model: onnx.ModelProto, **entries: str) -> onnx.ModelProto:
    for key, value in entries.items():
        model.metadata_props.add(key=key, value=value)
    return model


def v8_export(
    path: Path, names: dict[int, str] | None = None, open_input: bool = False, imgsz: str | None = None
) -> Path:
    """The shipped model re-exported in the YOLOv8 layout; `names` go into its metadata as
    ultralytics writes them (str of a dict); `open_input` leaves the input's height and width open."""
    model = onnx.load(str(WEIGHTS))
    graph = model.graph
    source = graph.output[0].name
    dims = graph.output[0].type.tensor_type.shape.dim
    boxes, classes = dims[1].dim_value, dims[2].dim_value - 5
    axis = _const(graph, "surgery_axis", [2])
    for name, (start, end) in {"box": (0, 4), "obj": (4, 5), "cls": (5, 5 + classes)}.items():
        graph.node.append(
            helper.make_node(
                "Slice",
                [
                    source,
                    _const(graph, f"surgery_{name}_start", [start]),
                    _const(graph, f"surgery_{name}_end", [end]),
                    axis,
                ],
                [f"surgery_{name}"],
            )
        )
    graph.node.append(helper.make_node("Mul", ["surgery_cls", "surgery_obj"], ["surgery_scores"]))
    graph.node.append(helper.make_node("Concat", ["surgery_box", "surgery_scores"], ["surgery_rows"], axis=2))
    graph.node.append(helper.make_node("Transpose", ["surgery_rows"], ["output0"], perm=[0, 2, 1]))
    del graph.output[:]
    graph.output.append(helper.make_tensor_value_info("output0", TensorProto.FLOAT, [1, 4 + classes, boxes]))
    if open_input:
        dims = graph.input[0].type.tensor_type.shape.dim
        dims[2].dim_param, dims[3].dim_param = "height", "width"
    entries = {"task": "detect"}
    if names is not None:
        entries["names"] = str(names)
    if imgsz is not None:
        entries["imgsz"] = imgsz
    onnx.save(with_metadata(model, **entries), str(path))
    return path


def v5_with_names(path: Path, names: dict[int, str]) -> Path:
    """The shipped model as it is, with ultralytics-style `names` metadata."""
    model = with_metadata(onnx.load(str(WEIGHTS)), names=str(names), stride="32")
    onnx.save(model, str(path))
    return path


def classifier(path: Path) -> Path:
    """A real ONNX model that is no detector: (1, 3, 64, 64) in, (1, 3) out."""
    node = helper.make_node("ReduceMean", ["images"], ["scores"], axes=[2, 3], keepdims=0)
    graph = helper.make_graph(
        [node],
        "classifier",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, 64, 64])],
        [helper.make_tensor_value_info("scores", TensorProto.FLOAT, [1, 3])],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    onnx.save(model, str(path))
    return path


def one_box_model(path: Path, side: int, box: tuple[float, float, float, float], **metadata: str) -> Path:
    """A YOLOv5-layout model (1, 3, side, side) -> (1, 1, 6) that always finds one box of one class at
    `box` (cx, cy, w, h in input pixels): where it lands on the picture shows how the input was padded."""
    row = numpy_helper.from_array(np.asarray([[[*box, 1.0, 1.0]]], dtype=np.float32), "row")
    nodes = [
        helper.make_node("ReduceMean", ["images"], ["mean"], axes=[0, 1, 2, 3], keepdims=0),
        helper.make_node("Mul", ["mean", "zero"], ["nothing"]),
        helper.make_node("Add", ["row", "nothing"], ["predictions"]),
    ]
    graph = helper.make_graph(
        nodes,
        "one_box",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, side, side])],
        [helper.make_tensor_value_info("predictions", TensorProto.FLOAT, [1, 1, 6])],
        initializer=[row, numpy_helper.from_array(np.zeros((), np.float32), "zero")],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    onnx.save(with_metadata(model, names=str({0: "Icon"}), **metadata), str(path))
    return path


def half_export(path: Path) -> Path:
    """The shipped model taking and giving float16 (as an export with half=True does), by casts at
    its ends."""
    model = onnx.load(str(WEIGHTS))
    graph = model.graph
    source_in, source_out = graph.input[0], graph.output[0]
    for node in graph.node:
        node.input[:] = ["images_float" if name == source_in.name else name for name in node.input]
    graph.node.insert(0, helper.make_node("Cast", [source_in.name], ["images_float"], to=TensorProto.FLOAT))
    graph.node.append(helper.make_node("Cast", [source_out.name], ["predictions_half"], to=TensorProto.FLOAT16))
    source_in.type.tensor_type.elem_type = TensorProto.FLOAT16
    dims = [d.dim_value for d in source_out.type.tensor_type.shape.dim]
    del graph.output[:]
    graph.output.append(helper.make_tensor_value_info("predictions_half", TensorProto.FLOAT16, dims))
    onnx.save(with_metadata(model, names=str(dict(enumerate(CLASSES)))), str(path))
    return path
