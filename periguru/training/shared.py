"""What the trainers of this package share: torch (or how to get it), one seed for everything, and
an atomic ONNX export. Imports torch only when called."""

from __future__ import annotations

import random
import sys
import warnings
from pathlib import Path

import numpy as np

TORCH_HINT = "training needs torch: pip install -e .[train]  (torch==2.13.0, the CPU wheel)"


def torch_or_explain():
    """torch, or None after saying how to install it."""
    try:
        import torch
    except ImportError:
        print(TORCH_HINT, file=sys.stderr)
        return None
    return torch


def seed_everything(torch, seed: int, threads: int = 0) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
    if threads:
        torch.set_num_threads(threads)


def export_onnx_file(
    net, example, path: Path, inputs: list[str], outputs: list[str], dynamic_axes: dict | None = None
) -> Path:
    """Writes `net` (in eval mode) to `path` through a partial file, so a crash leaves no half model."""
    import torch

    partial = path.with_suffix(".onnx.partial")
    with warnings.catch_warnings():  # the TorchScript exporter needs no onnxscript; torch calls it legacy
        warnings.simplefilter("ignore", DeprecationWarning)
        torch.onnx.export(
            net,
            example,
            str(partial),
            input_names=inputs,
            output_names=outputs,
            dynamic_axes=dynamic_axes,
            opset_version=17,
            dynamo=False,
        )
    partial.replace(path)
    return path
