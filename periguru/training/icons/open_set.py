"""How a labeller does on a family of glyphs it was not trained on: the share of crops it labels
wrong (any label that is not one of the crop's right ones, where "no label" may be the only right
one), the share of crops that have a right label which it labels right, and the least confidence
that keeps the wrong share under a target (chosen on a tuning family, never on the one reported)."""

from __future__ import annotations

import numpy as np

# never under 0.5, the confidence the labeller had before it learnt to reject: a box on no glyph stays unlabelled
CONFIDENCES = tuple(round(c, 2) for c in np.arange(0.5, 1.0, 0.05)) + (0.97, 0.98, 0.99)


def decisions(probabilities: np.ndarray, glyphs: list[str], confidence: float) -> list[str]:
    """The glyph each crop is labelled with, "" where it stays unlabelled (the labeller's own rule)."""
    best = probabilities.argmax(1)
    sure = probabilities.max(1) >= confidence
    return [glyphs[k] if ok else "" for k, ok in zip(best, sure)]


def open_set_scores(labels: list[str], right: list[frozenset]) -> dict:
    wrong = sum(1 for label, ok in zip(labels, right) if label and label not in ok)
    answerable = [(label, ok) for label, ok in zip(labels, right) if ok]
    hits = sum(1 for label, ok in answerable if label in ok)
    return {
        "wrong_rate": round(wrong / max(len(labels), 1), 4),
        "right_rate": round(hits / max(len(answerable), 1), 4),
        "count": len(labels),
        "answerable": len(answerable),
    }


def least_confidence(probabilities: np.ndarray, glyphs: list[str], right: list[frozenset], target: float) -> float:
    """The smallest confidence of CONFIDENCES whose wrong share is at most `target` (the largest if none)."""
    for confidence in CONFIDENCES:
        if open_set_scores(decisions(probabilities, glyphs, confidence), right)["wrong_rate"] <= target:
            return float(confidence)
    return float(CONFIDENCES[-1])
