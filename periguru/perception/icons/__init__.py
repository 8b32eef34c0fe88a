"""Icon labeller `classifier`: a small CNN trained here on the simulated phone's icon glyphs
(`python -m periguru.perception.icons.train`, see weights/TRAINING.md), run by onnxruntime. Every
`Icon` gets the spoken name of its glyph ("shopping cart") when the network is sure enough."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ... import hookimpl
from ...elements import Element
from ...errors import PluginError
from ...sim.render.icons import spoken_name  # the glyph's name as the phone's screen reader says it
from ..onnx_offline import model_session
from .preprocess import icon_input

WEIGHTS = Path(__file__).parent / "weights" / "icon-classifier.onnx"
LABELS_FILE = "labels.json"  # next to the model: glyph names in output order, "" for "not an icon"


def _class_names(model: Path) -> list[str]:
    path = model.with_name(LABELS_FILE)
    try:
        names = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise PluginError(f"icon_labeller 'classifier': cannot read the class names {path}: {exc}") from None
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise PluginError(f"icon_labeller 'classifier': {path} must be a JSON list of icon names")
    return names


class IconClassifier:
    def __init__(self, model: str = "", confidence: float = 0.5):
        path = Path(model).expanduser() if model else WEIGHTS
        if not path.is_file():
            raise PluginError(f"icon_labeller 'classifier': no model file at {path}; train one with "
                              "`python -m periguru.perception.icons.train` or set icon_labeller.model")
        if not 0 <= confidence <= 1:
            raise PluginError(f"icon_labeller 'classifier': confidence must lie in [0, 1], got {confidence}")
        self.session = model_session(str(path), "icon_labeller 'classifier'", threads=1)  # a few dozen 32x32 crops
        self.names = _class_names(path)
        node = self.session.get_inputs()[0]  # (batch, 1, side, side)
        self.input_name, self.side = node.name, int(node.shape[-1])
        outputs = self.session.get_outputs()[0].shape[-1]
        if outputs != len(self.names):
            raise PluginError(f"icon_labeller 'classifier': the model has {outputs} classes but "
                              f"{path.with_name(LABELS_FILE)} names {len(self.names)}")
        self.confidence = confidence

    def label(self, image: np.ndarray, elements: list[Element]) -> list[Element]:
        icons = [e for root in elements for e in root.walk() if e.cls == "Icon"]
        if not icons:
            return elements
        batch = np.stack([icon_input(image, e.box, self.side) for e in icons])[:, None]
        scores = self.session.run(None, {self.input_name: batch})[0]
        for element, row in zip(icons, scores):
            best = int(np.argmax(row))
            if row[best] >= self.confidence and self.names[best]:
                element.label = spoken_name(self.names[best])
        return elements


@hookimpl
def register_icon_labellers(register):
    register("classifier", IconClassifier)
