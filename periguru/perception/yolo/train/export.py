"""The trained network as an ONNX graph that decodes its own boxes, for onnxruntime."""
from __future__ import annotations

import copy
import warnings
from pathlib import Path

import torch


def export_onnx(model: torch.nn.Module, size: tuple[int, int], path: Path) -> Path:
    net = copy.deepcopy(model).eval()
    net.decode = True
    dummy = torch.zeros(1, 3, size[1], size[0])
    partial = path.with_suffix(".onnx.partial")
    with warnings.catch_warnings():  # the TorchScript exporter needs no onnxscript; torch calls it legacy
        warnings.simplefilter("ignore", DeprecationWarning)
        torch.onnx.export(net, dummy, str(partial), input_names=["images"], output_names=["predictions"],
                          opset_version=17, dynamo=False)
    partial.replace(path)
    return path
