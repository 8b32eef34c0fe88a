"""The `classifier` icon labeller on the family it was trained on and on one it never saw.

    python benchmarks/icons.py --json

Trained family (Material Icons, as the simulated phone draws them), in held-out themes only: every
learnt glyph drawn `--per-glyph` times as `periguru.training.icons.glyphs` draws them, and the Icon
nodes of the ten apps' screens (the first `--screens` of them) at their own boxes and at what the
`uied` detector boxes there; its boxes on no glyph should stay unlabelled. Held-out family: every
Font Awesome 5 Free glyph (solid and regular, from the qtawesome package) drawn `--per-glyph` times
on held-out themes' colours, scored against answer_keys/fontawesome5.yaml: a label that is not a
right one is wrong, and for most glyphs "no label" is the only right answer. The last line of
stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from periguru.evaluation.held_out import HELD_OUT_THEMES
from periguru.perception.icons import IconClassifier


def _held_out_theme_styles():
    from periguru.sim.render.themes import parse_theme

    return [parse_theme(t) for t in HELD_OUT_THEMES]


def trained_family(labeller: IconClassifier, per_glyph: int, screens: int, seed: int) -> dict:
    from periguru.training.icons.classes import icon_classes
    from periguru.training.icons.glyphs import glyph_samples
    from periguru.training.icons.validation import validation_crops

    classes = icon_classes()
    if [c.glyph for c in labeller.classes] != classes.labels:
        raise SystemExit("the model's classes (labels.json) are not the glyphs the phone draws: retrain it")
    side = labeller.side
    drawn = glyph_samples(list(classes.names), per_glyph, seed + 7, side, _held_out_theme_styles())
    at_nodes, on_glyphs, on_nothing = (c.arrays() for c in validation_crops(classes, side, 1, 0, seed, limit=screens))
    glyph_crops = [drawn, at_nodes, on_glyphs]
    images = np.concatenate([c[0] for c in glyph_crops])
    truth = np.concatenate([c[1] for c in glyph_crops])
    probabilities = labeller.session.run(None, {labeller.input_name: (images[:, None] / 255.0).astype(np.float32)})[0]
    chosen = labeller.choose(images / 255.0)
    labelled = [k is not None for k in chosen]
    right_when_labelled = [k == t for k, t in zip(chosen, truth) if k is not None]
    nothing = labeller.choose(on_nothing[0] / 255.0)
    return {
        "trained_top1": round(float((probabilities.argmax(1) == truth).mean()), 4),
        "trained_labelled_rate": round(float(np.mean(labelled)), 4),
        "trained_labelled_right": round(float(np.mean(right_when_labelled)) if right_when_labelled else 0.0, 4),
        "no_glyph_labelled_rate": round(float(np.mean([k is not None for k in nothing])) if nothing else 0.0, 4),
        "counts_trained": {
            "drawn": len(drawn[1]),
            "icon_nodes": len(at_nodes[1]),
            "uied_on_glyphs": len(on_glyphs[1]),
            "uied_on_no_glyph": len(nothing),
        },
    }


def held_out_family(labeller: IconClassifier, per_glyph: int, seed: int, family: str) -> dict:
    from periguru.training.icons.answer_key import answer_key
    from periguru.training.icons.families import family_glyphs
    from periguru.training.icons.family_crops import family_samples
    from periguru.training.icons.open_set import open_set_scores

    glyphs = [c.glyph for c in labeller.classes]
    key = answer_key(family, {g for g in glyphs if g})
    members = list(family_glyphs(family))
    crops = family_samples(members, per_glyph, seed, labeller.side, _held_out_theme_styles())
    labels = [glyphs[k] if k is not None else "" for k in labeller.choose(crops / 255.0)]
    right = [key.accepted(g) for g in members for _ in range(per_glyph)]
    scores = open_set_scores(labels, right)
    wrong = {}
    for glyph, label, ok in zip((g for g in members for _ in range(per_glyph)), labels, right):
        if label and label not in ok:
            wrong[f"{glyph.name} -> {label}"] = wrong.get(f"{glyph.name} -> {label}", 0) + 1
    return {
        "held_out_wrong_rate": scores["wrong_rate"],
        "held_out_right_rate": scores["right_rate"],
        "held_out_labelled_rate": round(sum(map(bool, labels)) / max(len(labels), 1), 4),
        "counts_held_out": {"crops": scores["count"], "with_a_right_label": scores["answerable"]},
        "held_out_wrong_examples": sorted(wrong, key=wrong.get, reverse=True)[:12],
    }


def main(argv=None) -> int:
    from periguru.training.icons.families import MEASURED_FAMILY

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="only the JSON line on stdout")
    parser.add_argument("--model", default="", help="an ONNX model (labels.json beside it); default: the shipped one")
    parser.add_argument("--confidence", type=float, default=None, help="default: the labeller's own")
    parser.add_argument("--per-glyph", type=int, default=2, help="drawn crops of each glyph, both families")
    parser.add_argument("--screens", type=int, default=40, help="held-out app screens for the trained family")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    settings = {"model": args.model} | ({"confidence": args.confidence} if args.confidence is not None else {})
    labeller = IconClassifier(**settings)
    started = time.time()
    result = {
        "held_out_family": MEASURED_FAMILY,
        "confidence": labeller.confidence,
        **trained_family(labeller, args.per_glyph, args.screens, args.seed),
        **held_out_family(labeller, args.per_glyph, args.seed, MEASURED_FAMILY),
    }
    result["counts"] = {**result.pop("counts_trained"), **result.pop("counts_held_out")}
    result["seconds"] = round(time.time() - started, 1)
    if not args.json:
        for name, value in result.items():
            print(f"{name}: {value}", file=sys.stderr)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
