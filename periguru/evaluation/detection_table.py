"""Detection scored as the paper's Table II: precision / recall / F1 at IoU 0.5, 0.75 and 0.95,
class-agnostic (a box matched one-to-one) and with the class (the matched box's class right too),
and the table printed with the paper's figures beside."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..geometry import Box
from .scoring import Truth, match

THRESHOLDS = (0.5, 0.75, 0.95)
PAPER_SOURCE = "PeriGuru paper, Table II: YOLOv5 on camera screenshots, precision / recall / F1"
# The paper's rows, named as `python -m periguru.training.yolo --augment` names the variants.
PAPER_TABLE_II: dict[str, dict[str, tuple[float, float, float]]] = {
    "baseline": {"0.5": (0.746, 0.850, 0.795), "0.75": (0.745, 0.800, 0.772), "0.95": (0.478, 0.702, 0.569)},
    "shape": {"0.5": (0.769, 0.876, 0.819), "0.75": (0.749, 0.876, 0.808), "0.95": (0.534, 0.715, 0.611)},
    "colour": {"0.5": (0.795, 0.844, 0.819), "0.75": (0.785, 0.844, 0.813), "0.95": (0.450, 0.678, 0.541)},
    "shape+colour": {"0.5": (0.788, 0.863, 0.824), "0.75": (0.779, 0.849, 0.812), "0.95": (0.799, 0.710, 0.752)},
}
PAPER_LABELS = {
    "baseline": "baseline",
    "shape": "shape aug.",
    "colour": "colour aug.",
    "shape+colour": "shape + colour",
}
_PAPER_ALIASES = {"none": "baseline", "color": "colour", "shape+color": "shape+colour"}


def paper_row(name: str) -> str | None:
    """The paper's row a measured row is compared with: its name without spaces ("shape + colour",
    "shape+color"), `none` for the baseline; None for a name the paper has no row for."""
    key = name.replace(" ", "").lower()
    key = _PAPER_ALIASES.get(key, key)
    return key if key in PAPER_TABLE_II else None


def prf(hits: int, predicted: int, truths: int) -> dict[str, Any]:
    p, r = hits / max(predicted, 1), hits / max(truths, 1)
    return {"precision": round(p, 3), "recall": round(r, 3), "f1": round(2 * p * r / max(p + r, 1e-9), 3)}


@dataclass
class DetectionCounts:
    """Matches summed over screens, at each threshold: boxes, and boxes of the right class."""

    predicted: int = 0
    truths: int = 0
    hits: dict[float, int] = field(default_factory=lambda: dict.fromkeys(THRESHOLDS, 0))
    class_hits: dict[float, int] = field(default_factory=lambda: dict.fromkeys(THRESHOLDS, 0))

    def add(self, truths: list[Truth], found: list[tuple[str, Box]]) -> None:
        """One screen: its truths and the detector's (class, box) pairs."""
        self.predicted += len(found)
        self.truths += len(truths)
        boxes_t, boxes_p = [t.box for t in truths], [box for _, box in found]
        for threshold in THRESHOLDS:
            pairs = match(boxes_t, boxes_p, threshold)
            self.hits[threshold] += len(pairs)
            self.class_hits[threshold] += sum(truths[i].cls == found[j][0] for i, j in pairs)

    def scores(self, with_class: bool = False) -> dict[str, Any]:
        """{"0.5": {"precision", "recall", "f1"}, "0.75": ..., "0.95": ...}"""
        hits = self.class_hits if with_class else self.hits
        return {str(t): prf(hits[t], self.predicted, self.truths) for t in THRESHOLDS}


def _cells(scores: dict[str, Any] | None) -> str:
    if scores is None:
        return "  ".join(f"{'-':^21s}" for _ in THRESHOLDS)
    return "  ".join(
        "{:.3f} / {:.3f} / {:.3f}".format(*(scores[str(t)][k] for k in ("precision", "recall", "f1")))
        for t in THRESHOLDS
    )


def table(rows: dict[str, dict[str, Any]], title: str, paper: bool = True) -> str:
    """Rows (name -> scores as `DetectionCounts.scores` gives them), each with the paper's row of the
    same variant beneath it; the paper's rows no measured row names follow (`paper`: False, none)."""
    width = max([*(len(n) + 2 for n in rows), *(len(label) + 4 for label in PAPER_LABELS.values())])
    head = "  ".join(f"{'IoU ' + str(t):^21s}" for t in THRESHOLDS)
    lines = [
        title,
        f"{'method':{width}s}{head}",
        f"{'':{width}s}" + "  ".join(f"{'P / R / F1':^21s}" for _ in THRESHOLDS),
    ]
    compared = set()
    for name, scores in rows.items():
        lines.append(f"{name:{width}s}{_cells(scores)}")
        same = paper_row(name) if paper else None
        if same is not None:
            compared.add(same)
            lines.append(f"{'  paper':{width}s}{_cells(paper_scores(same))}")
    rest = [k for k in PAPER_TABLE_II if k not in compared] if paper else []
    if rest:
        lines.append(f"the paper ({PAPER_SOURCE}):")
        lines += [f"{'  ' + PAPER_LABELS[k]:{width}s}{_cells(paper_scores(k))}" for k in rest]
    return "\n".join(lines)


def paper_scores(row: str) -> dict[str, Any]:
    return {t: dict(zip(("precision", "recall", "f1"), v)) for t, v in PAPER_TABLE_II[row].items()}
