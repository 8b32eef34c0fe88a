"""Detector `yolov5`: a YOLOv5-family network trained here on the simulated phone's screens
(`python -m periguru.training.yolo`, see weights/TRAINING.md), run by onnxruntime."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ... import hookimpl
from ...elements import Element
from ...errors import PluginError
from ...geometry import Box
from ..onnx_offline import model_session
from .classes import CLASSES, REPORTED_AS
from .decode import CONFIDENCE, OVERLAP, detections
from .letterbox import letterbox

WEIGHTS = Path(__file__).parent / "weights" / "gui-yolov5.onnx"


class Yolov5Detector:
    def __init__(self, model: str = "", confidence: float = CONFIDENCE, overlap: float = OVERLAP):
        path = Path(model).expanduser() if model else WEIGHTS
        if not path.is_file():
            raise PluginError(
                f"detector 'yolov5': no model file at {path}; train one with "
                "`python -m periguru.training.yolo` or set detector.model"
            )
        if not 0 < confidence < 1 or not 0 < overlap <= 1:
            raise PluginError(
                "detector 'yolov5': confidence must lie in (0, 1) and overlap in (0, 1], "
                f"got {confidence} and {overlap}"
            )
        self.session = model_session(str(path), "detector 'yolov5'")
        shape = self.session.get_inputs()[0].shape  # (1, 3, height, width)
        self.input_size = (int(shape[3]), int(shape[2]))
        classes = int(self.session.get_outputs()[0].shape[-1]) - 5
        if not 1 <= classes <= len(CLASSES):
            raise PluginError(
                f"detector 'yolov5': {path} predicts {classes} classes; this version knows "
                f"{len(CLASSES)} ({', '.join(CLASSES)})"
            )
        self.confidence, self.overlap = confidence, overlap

    def detect(self, image: np.ndarray) -> list[Element]:
        fitted, scale = letterbox(image, self.input_size)
        batch = np.ascontiguousarray(fitted.transpose(2, 0, 1)[None], dtype=np.float32) / 255.0
        rows = self.session.run(None, {self.session.get_inputs()[0].name: batch})[0][0]
        boxes, _, classes = detections(rows, self.confidence, self.overlap)
        height, width = image.shape[:2]
        found = []
        for box, k in zip(boxes / scale, classes):
            name = CLASSES[int(k)]
            clipped = Box(*box.tolist()).clipped(width, height)
            if clipped.width >= 1 and clipped.height >= 1:
                found.append(Element(0, REPORTED_AS.get(name, name), clipped, source="yolov5"))
        return found


@hookimpl
def register_detectors(register):
    register("yolov5", Yolov5Detector)
