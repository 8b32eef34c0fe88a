"""Detector-alone scores of exported models side by side, on the validation screens (the ten apps in
held-out themes), on varied screens of a seed the training never draws, each optionally through
the paper's augmentations (as a camera would change them), and on the real development set
(data/real_screens) where it is there: its labels have no list items and no keyboard keys, so
predicted Blocks and Keys are left out there (perception groups them; they are not scored).

    python -m periguru.training.yolo.compare periguru/perception/yolo/weights/gui-yolov5.onnx /tmp/new/gui-yolov5.onnx

`--shift DX DY` moves every screen's content that many input pixels (the padding grey where it
left), as a camera frame or another letterbox would place it: how position-sensitive a model is.

Prints one JSON object: per model, per set, precision, recall and F1 at IoU 0.5."""

from __future__ import annotations

import argparse
import json
import random
import sys
from pathlib import Path

import numpy as np

from ...perception.yolo.classes import CLASSES
from ...perception.yolo.decode import CONFIDENCE, OVERLAP
from ...perception.yolo.letterbox import PAD_VALUE, letterbox
from .augment import CHOICES, augmented, parse_augment, warped
from .data import _varied_sample
from .evaluate import detector_scores
from .validation import validation_samples

UNSEEN_SEED = "periguru-yolo-compare"  # the training draws varied screens from "periguru-yolo-varied:<seed>"


def _sets(count: int, size, augment: str) -> dict:
    kinds = parse_augment(augment)
    rng = random.Random(f"{UNSEEN_SEED}:augment")
    sets = {
        "apps_held_out_themes": list(validation_samples(count, 0, size)),
        "varied_unseen": [_varied_sample(random.Random(f"{UNSEEN_SEED}:{i}"), size, i) for i in range(count)],
    }
    out = {}
    for name, made in sets.items():
        pairs = [augmented(s.image, s.labels, kinds, rng, chance=1.0) for s in made]
        out[name] = (np.stack([p[0] for p in pairs]), [p[1] for p in pairs])
    return out


UNSCORED_ON_REAL = (CLASSES.index("Block"), CLASSES.index("Key"))


def real_set(size) -> tuple[np.ndarray, list[np.ndarray]] | None:
    """The reviewed real screens, letterboxed, with their labels in the detector's classes."""
    from ...evaluation.real_screens import LabelError, screens

    images, labels = [], []
    try:
        for _name, image, truths in screens():
            boxed, scale = letterbox(image, size)
            rows = [
                (CLASSES.index(t.cls), *(v * scale for v in (t.box.x0, t.box.y0, t.box.x1, t.box.y1)))
                for t in truths
                if t.cls in CLASSES
            ]
            images.append(boxed)
            labels.append(np.asarray(rows, np.float32).reshape(-1, 5))
    except LabelError:
        return None
    return (np.stack(images), labels) if images else None


def _scored_on_real(rows: np.ndarray) -> np.ndarray:
    return rows[~np.isin(rows[:, 5:].argmax(1), UNSCORED_ON_REAL)]


def shifted(sets: dict, dx: int, dy: int) -> dict:
    """Every set's pictures and boxes moved by (dx, dy) input pixels."""
    move = np.float64([[1, 0, dx], [0, 1, dy], [0, 0, 1]])
    out = {}
    for name, (images, labels) in sets.items():
        pairs = [warped(image, rows, move, random.Random(0), PAD_VALUE) for image, rows in zip(images, labels)]
        out[name] = (np.stack([p[0] for p in pairs]), [p[1] for p in pairs])
    return out


def scores(model: Path, sets: dict) -> dict:
    import onnxruntime as ort

    options = ort.SessionOptions()
    options.intra_op_num_threads = 1
    session = ort.InferenceSession(str(model), options, providers=["CPUExecutionProvider"])
    out = {}
    for name, (images, labels) in sets.items():
        decoded = []
        for image in images:
            x = image.transpose(2, 0, 1)[None].astype(np.float32) / 255.0
            rows = session.run(None, {"images": x})[0][0]
            decoded.append(_scored_on_real(rows) if name == "real" else rows)
        out[name] = detector_scores(decoded, labels, CONFIDENCE, OVERLAP)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m periguru.training.yolo.compare", description=__doc__.splitlines()[0]
    )
    parser.add_argument("models", type=Path, nargs="+")
    parser.add_argument("--count", type=int, default=60, help="screens per set")
    parser.add_argument("--augment", default="none", choices=CHOICES)
    parser.add_argument("--input", type=int, nargs=2, default=(320, 704), metavar=("WIDTH", "HEIGHT"))
    parser.add_argument("--shift", type=int, nargs=2, default=(0, 0), metavar=("DX", "DY"), help="input pixels")
    args = parser.parse_args(argv)
    sets = _sets(args.count, tuple(args.input), args.augment)
    real = real_set(tuple(args.input))
    if real is not None:
        sets["real"] = real
    if any(args.shift):
        sets = shifted(sets, *args.shift)
    report = {"count": args.count, "augment": args.augment, "shift": list(args.shift), "models": {}}
    for model in args.models:
        report["models"][str(model)] = scores(model, sets)
        print(json.dumps({str(model): report["models"][str(model)]}), file=sys.stderr)
    print(json.dumps(report))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
