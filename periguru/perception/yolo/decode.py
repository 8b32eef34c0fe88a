"""From the network's decoded rows to boxes: score = objectness x class (a YOLOv5 export; a YOLOv8
export has no objectness), a threshold, then one NMS over all classes (a widget is one thing, not a
Text and a TextButton at once)."""

from __future__ import annotations

import cv2
import numpy as np

# Chosen on the training themes (benchmarks/detector.py over light, dark, ocean): objectness learns
# the IoU, so a right box scores ~0.7-0.9 and a doubtful one ~0.3-0.5.
CONFIDENCE = 0.65
OVERLAP = 0.6


def detections(
    rows: np.ndarray,
    confidence: float,
    overlap: float,
    objectness: bool = True,
    kept: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """`rows` (n, 5 + classes): cx, cy, w, h, objectness, class scores; without `objectness`
    (n, 4 + classes). `kept` (classes,) bool: a box whose best class is not kept is left out before
    NMS, so that it suppresses nothing. Returns (boxes (k, 4) as x0, y0, x1, y1, scores (k,),
    classes (k,)), best first."""
    class_scores = rows[:, 5:] * rows[:, 4:5] if objectness else rows[:, 4:]
    classes = class_scores.argmax(1)
    scores = class_scores[np.arange(len(rows)), classes]
    keep = scores >= confidence
    if kept is not None:
        keep &= kept[classes]
    rows, scores, classes = rows[keep], scores[keep], classes[keep]
    xywh = np.column_stack((rows[:, 0] - rows[:, 2] / 2, rows[:, 1] - rows[:, 3] / 2, rows[:, 2], rows[:, 3]))
    chosen = cv2.dnn.NMSBoxes(xywh.tolist(), scores.tolist(), confidence, overlap) if len(rows) else []
    chosen = np.asarray(chosen, dtype=np.int64).reshape(-1)
    chosen = chosen[np.argsort(-scores[chosen])]
    boxes = xywh[chosen].copy()
    boxes[:, 2:] += boxes[:, :2]
    return boxes, scores[chosen], classes[chosen]
