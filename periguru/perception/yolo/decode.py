"""From the network's decoded rows to boxes: score = objectness x class, a threshold, then one NMS
over all classes (a widget is one thing, not a Text and a TextButton at once)."""

from __future__ import annotations

import cv2
import numpy as np

# Chosen on the training themes (benchmarks/detector.py over light, dark, ocean): objectness learns
# the IoU, so a right box scores ~0.7-0.9 and a doubtful one ~0.3-0.5.
CONFIDENCE = 0.65
OVERLAP = 0.6


def detections(rows: np.ndarray, confidence: float, overlap: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """`rows` (n, 5 + classes): cx, cy, w, h, objectness, class scores. Returns (boxes (k, 4) as
    x0, y0, x1, y1, scores (k,), classes (k,)), best first."""
    class_scores = rows[:, 5:] * rows[:, 4:5]
    classes = class_scores.argmax(1)
    scores = class_scores[np.arange(len(rows)), classes]
    keep = scores >= confidence
    rows, scores, classes = rows[keep], scores[keep], classes[keep]
    xywh = np.column_stack((rows[:, 0] - rows[:, 2] / 2, rows[:, 1] - rows[:, 3] / 2, rows[:, 2], rows[:, 3]))
    chosen = cv2.dnn.NMSBoxes(xywh.tolist(), scores.tolist(), confidence, overlap) if len(rows) else []
    chosen = np.asarray(chosen, dtype=np.int64).reshape(-1)
    chosen = chosen[np.argsort(-scores[chosen])]
    boxes = xywh[chosen].copy()
    boxes[:, 2:] += boxes[:, :2]
    return boxes, scores[chosen], classes[chosen]
