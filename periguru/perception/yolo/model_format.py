"""What a YOLO ONNX export looks like from outside: its input size and its output layout.

    YOLOv5 (and this project's model): output (1, N, 5 + classes), rows cx, cy, w, h, objectness,
                                       class scores
    YOLOv8 / YOLO11 (ultralytics):     output (1, 4 + classes, N), no objectness

Boxes are in the input's pixels in both. The class count comes from the names where the model or a
YAML gives them (and must agree with the output), else from the layout."""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

from ...errors import PluginError

WHO = "detector 'yolov5'"
DEFAULT_SIDE = 640  # ultralytics' export size, for a model whose input size is left open
NMS_HINT = "; an export with NMS inside gives (1, 300, 6): export it again without (ultralytics: nms=False)"
EXPECTED_OUTPUT = "a YOLOv5 export's (1, N, 5 + classes) or a YOLOv8 export's (1, 4 + classes, N)"


@dataclass(frozen=True)
class ModelFormat:
    input_size: tuple[int, int]  # width, height
    channels_last: bool  # rows are (N, C) as in YOLOv5; else (C, N) as in YOLOv8
    objectness: bool
    classes: int


def _dims(shape) -> list[int | None]:
    return [d if isinstance(d, int) and d > 0 else None for d in shape]


def input_size(shape, metadata: dict[str, str], model: Path) -> tuple[int, int]:
    """(width, height) of the model's input (1, 3, H, W); metadata `imgsz` ([H, W]) or 640 where open."""
    dims = _dims(shape)
    if len(dims) != 4 or dims[1] not in (3, None):
        raise PluginError(
            f"{WHO}: {model} takes an input of shape {tuple(shape)}; expected an image batch (1, 3, height, width)"
        )
    height, width = dims[2], dims[3]
    if height is None or width is None:
        try:
            size = ast.literal_eval(metadata.get("imgsz", "None"))
        except (ValueError, SyntaxError):
            size = None
        if isinstance(size, int):
            size = [size, size]
        if isinstance(size, (list, tuple)) and len(size) == 2 and all(isinstance(s, int) and s > 0 for s in size):
            height, width = height or size[0], width or size[1]
        height, width = height or DEFAULT_SIDE, width or DEFAULT_SIDE
    return int(width), int(height)


def output_format(shape, names: int | None, model: Path, input_wh: tuple[int, int]) -> ModelFormat:
    """The layout of the output `shape`; `names`: how many class names are known (None: none are)."""
    dims = _dims(shape)
    if len(dims) != 3 or dims[0] not in (1, None) or (dims[1] is None and dims[2] is None):
        raise PluginError(f"{WHO}: {model} gives an output of shape {tuple(shape)}; expected {EXPECTED_OUTPUT}")
    a, b = dims[1], dims[2]
    fits = {4 + names, 5 + names} if names is not None else set()
    if b in fits or a in fits:  # the names say which axis holds a box's values
        channels_last = b in fits
    else:  # the boxes are the longer axis
        channels_last = a is None or (b is not None and b < a)
    channels = int(b if channels_last else a)  # type: ignore[arg-type]
    if names is not None:
        if channels == 5 + names:
            objectness = True
        elif channels == 4 + names:
            objectness = False
        else:
            raise PluginError(
                f"{WHO}: {model} predicts {channels} values per box, which fits neither {names} classes "
                f"with objectness ({5 + names}, YOLOv5) nor without ({4 + names}, YOLOv8): the class "
                "names do not belong to this model (detector.classes, or the model's metadata 'names')"
                + (NMS_HINT if channels == 6 else "")
            )
    else:
        objectness = channels_last  # YOLOv5 exports are (1, N, 5 + classes), YOLOv8 ones (1, 4 + classes, N)
    classes = channels - (5 if objectness else 4)
    if classes < 1:
        raise PluginError(
            f"{WHO}: {model} gives an output of shape {tuple(shape)} ({channels} values per box); "
            f"expected {EXPECTED_OUTPUT}, e.g. (1, 25200, 17) or (1, 16, 8400) for 12 classes"
        )
    return ModelFormat(input_wh, channels_last, objectness, classes)
