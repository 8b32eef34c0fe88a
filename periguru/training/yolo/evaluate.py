"""Precision, recall and F1 at IoU 0.5 of the detector alone on held-out screens, class-agnostic and
with the class right, through the same decoding the plugin uses."""

from __future__ import annotations

import numpy as np

from ...evaluation.scoring import match
from ...geometry import Box
from ...perception.yolo.decode import detections


def detector_scores(decoded: list[np.ndarray], labels: list[np.ndarray], confidence: float, overlap: float) -> dict:
    truths = predicted = hits = class_hits = 0
    for rows, label in zip(decoded, labels):
        boxes, _, classes = detections(rows, confidence, overlap)
        truth_boxes = [Box(*r[1:5]) for r in label]
        found = [Box(*b) for b in boxes.tolist()]
        pairs = match(truth_boxes, found, 0.5)
        truths, predicted, hits = truths + len(truth_boxes), predicted + len(found), hits + len(pairs)
        class_hits += sum(int(label[i][0]) == int(classes[j]) for i, j in pairs)
    precision, recall = hits / max(predicted, 1), hits / max(truths, 1)
    f1 = 2 * precision * recall / max(precision + recall, 1e-9)
    cp, cr = class_hits / max(predicted, 1), class_hits / max(truths, 1)
    return {
        "precision_50": round(precision, 4),
        "recall_50": round(recall, 4),
        "f1_50": round(f1, 4),
        "class_f1_50": round(2 * cp * cr / max(cp + cr, 1e-9), 4),
        "truths": truths,
    }
