"""Detector `yolov5`: a YOLOv5-family network trained here on the simulated phone's screens
(`python -m periguru.training.yolo`, see weights/TRAINING.md), run by onnxruntime.

It also runs a model you bring: `detector.model=PATH.onnx`, any YOLOv5- or YOLOv8-format ONNX export
(ultralytics' `export format=onnx`, without NMS). The input size is read from the model, the output
layout from its shape, the class names from its metadata or `detector.classes=data.yaml`; names are
mapped to perception's classes by `class_map.PERCEPTION_CLASS`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ... import hookimpl
from ...elements import Element
from ...errors import PluginError
from ...geometry import Box
from ..onnx_offline import model_session
from .class_map import perception_classes
from .class_names import names_in_metadata, names_in_yaml
from .classes import CLASSES
from .decode import CONFIDENCE, OVERLAP, detections
from .letterbox import centred_letterbox, letterbox
from .model_format import ModelFormat, input_size, output_format
from .refine import refined

WEIGHTS = Path(__file__).parent / "weights" / "gui-yolov5.onnx"
WHO = "detector 'yolov5'"
PADDINGS = ("auto", "centre", "corner")
EXPECTED_MODEL = "a YOLOv5 or YOLOv8 detection model exported to ONNX (ultralytics: `export format=onnx`)"


class Yolov5Detector:
    """`model`: an ONNX file ("" = the shipped one; a bare name such as gui-yolov5-real.onnx picks
    another file shipped in weights/); `classes`: a data.yaml naming its classes when
    the model's metadata does not; `unknown_classes`: keep or drop classes perception does not know;
    `refine`: each box's edges snapped to the picture at full resolution (refine.py);
    `padding`: where the letterbox pads, `centre` (as ultralytics trains and predicts) or `corner`
    (right and bottom, as this project's model was trained); `auto`: centre for an export carrying
    ultralytics' metadata (`stride`), else corner."""

    def __init__(
        self,
        model: str = "",
        confidence: float = CONFIDENCE,
        overlap: float = OVERLAP,
        classes: str = "",
        unknown_classes: str = "keep",
        padding: str = "auto",
        refine: bool = True,
    ):
        path = Path(model).expanduser() if model else WEIGHTS
        if model and not path.is_file() and (WEIGHTS.parent / model).is_file():
            path = WEIGHTS.parent / model  # one of the shipped models, by its file name
        if not path.is_file():
            raise PluginError(
                f"{WHO}: no model file at {path}; train one with "
                "`python -m periguru.training.yolo` or set detector.model"
            )
        if not 0 < confidence < 1 or not 0 < overlap <= 1:
            raise PluginError(
                f"{WHO}: confidence must lie in (0, 1) and overlap in (0, 1], got {confidence} and {overlap}"
            )
        if padding not in PADDINGS:
            raise PluginError(f"{WHO}: padding must be one of {', '.join(PADDINGS)}, got {padding!r}")
        try:
            self.session = model_session(str(path), WHO)
        except PluginError as error:
            raise PluginError(f"{error} (expected {EXPECTED_MODEL})") from None
        metadata = dict(self.session.get_modelmeta().custom_metadata_map)
        names = names_in_yaml(Path(classes).expanduser()) if classes else names_in_metadata(metadata, path)
        self.input_size = input_size(self.session.get_inputs()[0].shape, metadata, path)
        self.format: ModelFormat = output_format(
            self.session.get_outputs()[0].shape, len(names) if names else None, path, self.input_size
        )
        if names is None:
            names = self._own_class_names(path)
        self.classes = perception_classes(names, unknown_classes, str(path))
        self.kept = np.array([c is not None for c in self.classes])
        self.centred = padding == "centre" or (padding == "auto" and "stride" in metadata)
        half = self.session.get_inputs()[0].type == "tensor(float16)"  # an export with half=True
        self.input_type = np.float16 if half else np.float32
        self.confidence, self.overlap = confidence, overlap
        self.refine = refine

    def _own_class_names(self, path: Path) -> list[str]:
        """A model without names is taken for one trained here (its classes a prefix of CLASSES)."""
        count = self.format.classes
        if not 1 <= count <= len(CLASSES):
            raise PluginError(
                f"{WHO}: {path} predicts {count} classes and names none; this version knows "
                f"{len(CLASSES)} ({', '.join(CLASSES)}): give the model's names with detector.classes=data.yaml"
            )
        return list(CLASSES[:count])

    def detect(self, image: np.ndarray) -> list[Element]:
        if self.centred:
            fitted, scale, offset = centred_letterbox(image, self.input_size)
        else:
            (fitted, scale), offset = letterbox(image, self.input_size), (0, 0)
        batch = (np.ascontiguousarray(fitted.transpose(2, 0, 1)[None], dtype=np.float32) / 255.0).astype(
            self.input_type
        )
        output = self.session.run(None, {self.session.get_inputs()[0].name: batch})[0][0].astype(np.float32, copy=False)
        rows = output if self.format.channels_last else output.T
        boxes, _, classes = detections(rows, self.confidence, self.overlap, self.format.objectness, self.kept)
        height, width = image.shape[:2]
        found = []
        boxes[:, [0, 2]] -= offset[0]
        boxes[:, [1, 3]] -= offset[1]
        for box, k in zip(boxes / scale, classes):
            name = self.classes[int(k)]
            clipped = Box(*box.tolist()).clipped(width, height)
            if name is not None and clipped.width >= 1 and clipped.height >= 1:
                found.append(Element(0, name, clipped, source="yolov5"))
        return refined(image, found) if self.refine else found


@hookimpl
def register_detectors(register):
    register("yolov5", Yolov5Detector)
