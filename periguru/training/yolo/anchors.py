"""Anchors fitted to the training boxes (YOLOv5's autoanchor idea): k-means on widths and heights
by IoU, nine of them, smallest three for stride 8."""

from __future__ import annotations

import numpy as np


def _iou_wh(boxes: np.ndarray, anchors: np.ndarray) -> np.ndarray:
    inter = np.minimum(boxes[:, None, 0], anchors[None, :, 0]) * np.minimum(boxes[:, None, 1], anchors[None, :, 1])
    return inter / (boxes[:, None].prod(-1) + anchors[None].prod(-1) - inter)


def fit_anchors(wh: np.ndarray, seed: int, k: int = 9, rounds: int = 60) -> np.ndarray:
    """(3, 3, 2) anchors in pixels, sorted by area."""
    wh = wh[(wh >= 2).all(1)].astype(np.float64)
    if len(wh) < k:
        raise ValueError(f"anchors need at least {k} training boxes, got {len(wh)}")
    rng = np.random.default_rng(seed)
    anchors = wh[rng.choice(len(wh), k, replace=False)]
    for _ in range(rounds):
        nearest = _iou_wh(wh, anchors).argmax(1)
        for j in range(k):
            members = wh[nearest == j]
            if len(members):
                anchors[j] = np.median(members, 0)
    anchors = anchors[np.argsort(anchors.prod(1))]
    return anchors.reshape(3, 3, 2).astype(np.float32)


def best_possible_recall(wh: np.ndarray, anchors: np.ndarray, threshold: float = 4.0) -> float:
    """Share of boxes that some anchor can reach (width and height ratios within `threshold`)."""
    ratio = wh[:, None] / anchors.reshape(-1, 2)[None]
    worst = np.maximum(ratio, 1 / ratio).max(-1)
    return float((worst.min(1) < threshold).mean())
