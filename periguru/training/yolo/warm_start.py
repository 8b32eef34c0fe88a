"""Fine-tuning from shipped weights: the exported ONNX graph's convolutions (batch norm folded into
them) loaded back into a `Yolo` of the same layout, and the metrics.json beside it for the anchors,
widths and input size. Batch norm is then an identity (mean 0, variance 1 - eps, weight 1, bias the
folded bias) and must stay in eval mode while training (`freeze_batch_norm`), so that the network
starts as exactly the shipped one."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch
from torch import nn

from .model import Conv, Yolo


def shipped_settings(onnx_path: Path) -> dict:
    """anchors, widths and input of the model at `onnx_path`, from the metrics.json beside it."""
    metrics = onnx_path.parent / "metrics.json"
    if not metrics.exists():
        raise FileNotFoundError(f"--init {onnx_path}: no metrics.json beside it to read the anchors and widths from")
    report = json.loads(metrics.read_text())
    return {
        "anchors": np.asarray(report["anchors"], np.float32),
        "widths": tuple(report["widths"]),
        "input": tuple(report["input"]),
    }


def _convs_in_call_order(model: Yolo, size: tuple[int, int]) -> list[nn.Conv2d]:
    order: list[nn.Conv2d] = []
    hooks = [
        m.register_forward_hook(lambda m, i, o: order.append(m)) for m in model.modules() if isinstance(m, nn.Conv2d)
    ]
    was_training, decode = model.training, model.decode
    model.eval()
    model.decode = False
    with torch.no_grad():
        model(torch.zeros(1, 3, size[1], size[0]))
    for h in hooks:
        h.remove()
    model.train(was_training)
    model.decode = decode
    return order


def load_onnx_weights(model: Yolo, onnx_path: Path, size: tuple[int, int]) -> None:
    import onnx
    from onnx import numpy_helper

    graph = onnx.load(str(onnx_path)).graph
    tensors = {t.name: numpy_helper.to_array(t) for t in graph.initializer}
    for node in graph.node:  # the exporter may fold equal tensors into one Constant
        if node.op_type == "Constant" and node.attribute and node.attribute[0].HasField("t"):
            tensors[node.output[0]] = numpy_helper.to_array(node.attribute[0].t)
    nodes = [n for n in graph.node if n.op_type == "Conv"]
    convs = _convs_in_call_order(model, size)
    if len(nodes) != len(convs):
        raise ValueError(f"{onnx_path} has {len(nodes)} convolutions, the model {len(convs)}: not the same layout")
    owner = {id(m.conv): m for m in model.modules() if isinstance(m, Conv)}
    with torch.no_grad():
        for conv, node in zip(convs, nodes):
            weight = tensors[node.input[1]]
            if tuple(weight.shape) != tuple(conv.weight.shape):
                raise ValueError(
                    f"{onnx_path}: a convolution of shape {weight.shape} where the model has {tuple(conv.weight.shape)}"
                )
            bias = tensors[node.input[2]] if len(node.input) > 2 else np.zeros(weight.shape[0], np.float32)
            conv.weight.copy_(torch.from_numpy(np.array(weight)))
            block = owner.get(id(conv))
            if block is None:  # a head: a plain convolution with its own bias
                conv.bias.copy_(torch.from_numpy(np.array(bias)))
                continue
            bn = block.bn
            bn.weight.fill_(1.0)
            bn.bias.copy_(torch.from_numpy(np.array(bias)))
            bn.running_mean.zero_()
            bn.running_var.fill_(1.0 - bn.eps)


def freeze_batch_norm(model: nn.Module) -> None:
    """Batch norm layers use their stored statistics (their weight and bias still learn)."""
    for m in model.modules():
        if isinstance(m, nn.BatchNorm2d):
            m.eval()
