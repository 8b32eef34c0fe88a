"""Scoring a perceived screen against ground truth: IoU matching, text accuracy, list recall and
reading-order agreement. Ground truth is given as plain `Truth` records, so that any source (the
simulated phone, a labelled dataset) can be scored the same way."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..geometry import Box
from ..screen import Screen

GROUPS = ("List", "ListItem", "Keyboard")


@dataclass
class Truth:
    cls: str
    box: Box
    text: str = ""
    rank: int = 0  # position in the natural reading order
    readable: bool = True  # its whole text is on screen (not cut by a scroll edge)


@dataclass
class ScreenScore:
    truths: int = 0
    predictions: int = 0
    matched: dict = field(default_factory=dict)  # IoU threshold -> matches (class-agnostic)
    matched_class: dict = field(default_factory=dict)  # IoU threshold -> matches of the right class
    chars: int = 0
    char_errors: int = 0
    list_items: int = 0
    list_items_found: int = 0
    list_items_predicted: int = 0
    tau: float | None = None
    missed: list = field(default_factory=list)  # truths unmatched at IoU 0.5
    spurious: list = field(default_factory=list)  # predictions unmatched at IoU 0.5


def match(truths: list[Box], predictions: list[Box], threshold: float) -> list[tuple[int, int]]:
    """One-to-one pairs (truth index, prediction index), greedily by IoU, each at least `threshold`."""
    pairs = sorted(
        ((t.iou(p), i, j) for i, t in enumerate(truths) for j, p in enumerate(predictions) if t.intersection(p) > 0),
        reverse=True,
    )
    used_t, used_p, out = set(), set(), []
    for iou, i, j in pairs:
        if iou < threshold:
            break
        if i not in used_t and j not in used_p:
            used_t.add(i)
            used_p.add(j)
            out.append((i, j))
    return out


def edit_distance(a: str, b: str) -> int:
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def kendall_tau(ranks: list[tuple[int, int]]) -> float | None:
    """Kendall's tau-a between two rankings given as (rank in one, rank in the other) pairs."""
    n = len(ranks)
    if n < 2:
        return None
    concordant = discordant = 0
    for i in range(n):
        for j in range(i + 1, n):
            s = (ranks[i][0] - ranks[j][0]) * (ranks[i][1] - ranks[j][1])
            concordant += s > 0
            discordant += s < 0
    return (concordant - discordant) / (n * (n - 1) / 2)


def _normal(text: str) -> str:
    """Spaces collapsed, case folded: screens restyle case ("NOTIFICATIONS" for Notifications)."""
    return " ".join(text.split()).casefold()


def text_errors(truth: str, read: str) -> tuple[int, int]:
    """(characters, edit distance) of a reading; a line the screen cuts with an ellipsis is
    compared on the part it shows."""
    truth, read = _normal(truth), _normal(read)
    cut = re.search(r"(…|[.…]{2,})$", read)
    if cut and not re.search(r"(…|[.…]{2,})$", truth):
        read = read[: cut.start()].rstrip()
        truth = truth[: len(read)]
    return len(truth), edit_distance(read, truth)


def score_screen(screen: Screen, truths: list[Truth], list_items: list[Box], thresholds=(0.5, 0.75)) -> ScreenScore:
    elements = [e for e in screen.walk() if e.cls not in GROUPS]
    position = {e.id: k for k, e in enumerate(screen.walk())}
    score = ScreenScore(truths=len(truths), predictions=len(elements))
    boxes_t, boxes_p = [t.box for t in truths], [e.box for e in elements]
    for threshold in thresholds:
        pairs = match(boxes_t, boxes_p, threshold)
        score.matched[threshold] = len(pairs)
        score.matched_class[threshold] = sum(truths[i].cls == elements[j].cls for i, j in pairs)
        if threshold == 0.5:
            score.missed = [truths[i] for i in set(range(len(truths))) - {i for i, _ in pairs}]
            score.spurious = [elements[j] for j in set(range(len(elements))) - {j for _, j in pairs}]
            score.tau = kendall_tau([(truths[i].rank, position[elements[j].id]) for i, j in pairs])
    for truth in truths:
        if not truth.text or not truth.readable:
            continue
        inside = sorted(
            (e for e in elements if e.text and truth.box.contains(e.box.center)), key=lambda e: position[e.id]
        )
        chars, errors = text_errors(truth.text, " ".join(e.text for e in inside))
        score.chars += chars
        score.char_errors += errors
    predicted_items = [e.box for e in screen.walk() if e.cls == "ListItem"]
    score.list_items, score.list_items_predicted = len(list_items), len(predicted_items)
    score.list_items_found = len(match(list_items, predicted_items, 0.5))
    return score


def summary(scores: list[ScreenScore]) -> dict:
    """Precision, recall and F1 at each IoU threshold, character accuracy, list item recall and
    precision, mean tau."""
    out: dict = {}
    truths = sum(s.truths for s in scores)
    predictions = sum(s.predictions for s in scores)
    for threshold, tag in ((0.5, "50"), (0.75, "75")):
        for suffix, key in (("", "matched"), ("_class", "matched_class")):
            hits = sum(getattr(s, key).get(threshold, 0) for s in scores)
            p = hits / predictions if predictions else 0.0
            r = hits / truths if truths else 0.0
            out[f"element_precision_{tag}{suffix}"] = round(p, 4)
            out[f"element_recall_{tag}{suffix}"] = round(r, 4)
            out[f"element_f1_{tag}{suffix}"] = round(2 * p * r / (p + r), 4) if p + r else 0.0
    chars = sum(s.chars for s in scores)
    out["ocr_char_accuracy"] = round(1 - sum(s.char_errors for s in scores) / chars, 4) if chars else None
    items = sum(s.list_items for s in scores)
    found, predicted = sum(s.list_items_found for s in scores), sum(s.list_items_predicted for s in scores)
    out["list_recall"] = round(found / items, 4) if items else None
    out["list_precision"] = round(found / predicted, 4) if predicted else None
    taus = [s.tau for s in scores if s.tau is not None]
    out["order_kendall_tau"] = round(sum(taus) / len(taus), 4) if taus else None
    return out


def truths_from_nodes(
    roots, size: tuple[int, int], min_dp: float = 4.0, min_item_dp: float = 16.0
) -> tuple[list[Truth], list[Box]]:
    """Ground truth from a UIAutomator-like tree (nodes with `vins`, `bounds`, `text`, `hint`,
    `children` and optionally `clip`): the elements, in a natural reading order (depth first,
    siblings line by line), and the list items. Nodes thinner than `min_dp` are left out, and
    list items scrolled almost out of sight (less than `min_item_dp` showing)."""
    from ..perception.chrome import dp
    from ..perception.sorters import rows_order

    least = min_dp * dp(size)
    truths: list[Truth] = []
    items: list[Box] = []

    def visit(nodes):
        for k in rows_order([n.bounds for n in nodes]):
            node = nodes[k]
            box = node.bounds
            if node.vins and box.width >= least and box.height >= least:
                if node.vins == "ListItem":
                    if min(box.width, box.height) >= min_item_dp * dp(size):
                        items.append(box)
                elif node.vins not in GROUPS:
                    clip = getattr(node, "clip", None)
                    cut = clip is not None and (box.y0 <= clip.y0 + 1 or box.y1 >= clip.y1 - 1)
                    truths.append(
                        Truth(
                            node.vins, box, node.text or getattr(node, "hint", ""), rank=len(truths), readable=not cut
                        )
                    )
            visit(node.children)

    visit(list(roots))
    return truths, items
