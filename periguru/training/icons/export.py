"""The trained network as an ONNX graph that returns class probabilities, any batch size."""

from __future__ import annotations

import copy
from pathlib import Path

import torch

from ..shared import export_onnx_file


class _Probabilities(torch.nn.Module):
    def __init__(self, net: torch.nn.Module):
        super().__init__()
        self.net = net

    def forward(self, x):
        return torch.softmax(self.net(x), dim=1)


def export_onnx(model: torch.nn.Module, side: int, path: Path) -> Path:
    net = _Probabilities(copy.deepcopy(model).eval()).eval()
    return export_onnx_file(
        net,
        torch.zeros(2, 1, side, side),
        path,
        ["crops"],
        ["probabilities"],
        {"crops": {0: "batch"}, "probabilities": {0: "batch"}},
    )
