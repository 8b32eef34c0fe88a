"""The trained network as an ONNX graph that returns class probabilities, any batch size."""
from __future__ import annotations

import copy
import warnings
from pathlib import Path

import torch


class _Probabilities(torch.nn.Module):
    def __init__(self, net: torch.nn.Module):
        super().__init__()
        self.net = net

    def forward(self, x):
        return torch.softmax(self.net(x), dim=1)


def export_onnx(model: torch.nn.Module, side: int, path: Path) -> Path:
    net = _Probabilities(copy.deepcopy(model).eval()).eval()
    partial = path.with_suffix(".onnx.partial")
    with warnings.catch_warnings():  # the TorchScript exporter needs no onnxscript; torch calls it legacy
        warnings.simplefilter("ignore", DeprecationWarning)
        torch.onnx.export(net, torch.zeros(2, 1, side, side), str(partial), input_names=["crops"],
                          output_names=["probabilities"], dynamic_axes={"crops": {0: "batch"},
                                                                         "probabilities": {0: "batch"}},
                          opset_version=17, dynamo=False)
    partial.replace(path)
    return path
