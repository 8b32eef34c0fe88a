"""Icon labeller `classifier`: a small CNN trained on the simulated phone's icon glyphs
(`python -m periguru.training.icons`, see weights/TRAINING.md), run by onnxruntime. Every
`Icon` gets the spoken name of its glyph ("shopping cart"), as weights/labels.json gives it, when
the network is sure enough; otherwise it stays unlabelled. It learnt to say nothing for glyphs of
other icon families, and its default confidence was chosen on one of those (weights/TRAINING.md), so
that an icon it does not know gets no label rather than a wrong one (benchmarks/icons.py)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ... import hookimpl
from ...elements import Element
from ...errors import PluginError
from ..onnx_offline import model_session
from .preprocess import icon_input

WEIGHTS = Path(__file__).parent / "weights" / "icon-classifier.onnx"
LABELS_FILE = "labels.json"  # next to the model: per output, the glyph and its spoken name ("" for "not an icon")
CONVERT = "python -m periguru.training.icons.labels"


@dataclass(frozen=True)
class IconClass:
    glyph: str  # the Material Icons name, "" for "not an icon"
    spoken: str  # what a screen reader says for it ("shopping cart")


def read_labels(path: Path) -> list[IconClass]:
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise PluginError(f"icon_labeller 'classifier': cannot read the class names {path}: {exc}") from None
    if isinstance(raw, list) and raw and all(isinstance(item, str) for item in raw):
        raise PluginError(
            f"icon_labeller 'classifier': {path} lists glyph names without their spoken names; "
            f"add them with `{CONVERT} {path}`"
        )
    if not isinstance(raw, list) or not all(
        isinstance(item, dict) and isinstance(item.get("glyph"), str) and isinstance(item.get("spoken"), str)
        for item in raw
    ):
        raise PluginError(
            f"icon_labeller 'classifier': {path} must be a JSON list of "
            '{"glyph": ..., "spoken": ...} objects, one per class of the model'
        )
    return [IconClass(item["glyph"], item["spoken"]) for item in raw]


class IconClassifier:
    def __init__(self, model: str = "", confidence: float = 0.5):
        path = Path(model).expanduser() if model else WEIGHTS
        if not path.is_file():
            raise PluginError(
                f"icon_labeller 'classifier': no model file at {path}; train one with "
                "`python -m periguru.training.icons` or set icon_labeller.model"
            )
        if not 0 <= confidence <= 1:
            raise PluginError(f"icon_labeller 'classifier': confidence must lie in [0, 1], got {confidence}")
        self.session = model_session(str(path), "icon_labeller 'classifier'", threads=1)  # a few dozen 32x32 crops
        self.classes = read_labels(path.with_name(LABELS_FILE))
        node = self.session.get_inputs()[0]  # (batch, 1, side, side)
        self.input_name, self.side = node.name, int(node.shape[-1])
        outputs = self.session.get_outputs()[0].shape[-1]
        if outputs != len(self.classes):
            raise PluginError(
                f"icon_labeller 'classifier': the model has {outputs} classes but "
                f"{path.with_name(LABELS_FILE)} names {len(self.classes)}"
            )
        self.confidence = confidence

    def label(self, image: np.ndarray, elements: list[Element]) -> list[Element]:
        icons = [e for root in elements for e in root.walk() if e.cls == "Icon"]
        if not icons:
            return elements
        chosen = self.choose(np.stack([icon_input(image, e.box, self.side) for e in icons]))
        for element, k in zip(icons, chosen):
            if k is not None:
                element.label = self.classes[k].spoken
        return elements

    def choose(self, inputs: np.ndarray) -> list[int | None]:
        """For (n, side, side) maps of `icon_input`, each one's class, or None where the network is
        not sure enough or sees no known glyph: then the icon stays unlabelled."""
        if not len(inputs):
            return []
        scores = self.session.run(None, {self.input_name: inputs.astype(np.float32)[:, None]})[0]
        best = scores.argmax(1)
        return [int(k) if row[k] >= self.confidence and self.classes[k].glyph else None for k, row in zip(best, scores)]


@hookimpl
def register_icon_labellers(register):
    register("classifier", IconClassifier)
