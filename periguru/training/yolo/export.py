"""The trained network as an ONNX graph that decodes its own boxes, for onnxruntime."""

from __future__ import annotations

import copy
from pathlib import Path

import torch

from ..shared import export_onnx_file


def export_onnx(model: torch.nn.Module, size: tuple[int, int], path: Path) -> Path:
    net = copy.deepcopy(model).eval()
    net.decode = True
    return export_onnx_file(net, torch.zeros(1, 3, size[1], size[0]), path, ["images"], ["predictions"])
