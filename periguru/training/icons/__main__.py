"""Train the `classifier` icon labeller on the simulated phone's glyphs and export it to ONNX.

    pip install -e .[train]
    python -m periguru.training.icons --per-glyph 160 --screens 800 --epochs 8 --seed 0

Writes <out>/icon-classifier.onnx, <out>/labels.json (each output's glyph and spoken name, "" for
"not an icon"; see labels.py), <out>/metrics.json (the command, seed, classes, sample counts, per-epoch losses and the
held-out accuracy) and <out>/TRAINING.md; keeps the epoch with the best accuracy on held-out themes."""

from __future__ import annotations

import argparse
import collections
import json
import math
import random
import sys
import time
from pathlib import Path

import numpy as np

from ...errors import PeriguruError
from ...perception.icons import LABELS_FILE, WEIGHTS
from ..shared import seed_everything, torch_or_explain
from .labels import write_labels

DEFAULT_OUT = WEIGHTS.parent  # where the `classifier` icon labeller loads its model
# held-out crops: Icon nodes at their boxes, the detector's boxes on glyphs, its boxes on no glyph
HELD_OUT_PARTS = ("at_nodes", "at_detections", "not_icons")


def _arguments(argv):
    parser = argparse.ArgumentParser(prog="python -m periguru.training.icons", description=__doc__.splitlines()[0])
    parser.add_argument("--per-glyph", type=int, default=160, help="drawn crops of every glyph")
    parser.add_argument("--screens", type=int, default=800, help="training screens (apps and generated)")
    parser.add_argument("--jitter", type=int, default=2, help="detector-like crops per Icon node, besides its box")
    parser.add_argument("--val-per-screen", type=int, default=2, help="held-out themes each app screen is drawn in")
    parser.add_argument("--val-generated", type=int, default=60, help="generated held-out screens")
    parser.add_argument("--val-limit", type=int, default=0, help="held-out screens at most (0: all)")
    parser.add_argument(
        "--reject-per-glyph", type=int, default=4, help="drawn crops of each glyph of the reject families (0: none)"
    )
    parser.add_argument("--tune-per-glyph", type=int, default=1, help="drawn crops of each tuning-family glyph")
    parser.add_argument(
        "--target-wrong", type=float, default=0.03, help="wrong-label share on the tuning family the confidence keeps"
    )
    parser.add_argument("--epochs", type=int, default=8)
    parser.add_argument("--batch", type=int, default=128)
    parser.add_argument("--lr", type=float, default=4e-3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--side", type=int, default=32, help="input side in pixels")
    parser.add_argument("--widths", type=int, nargs=4, default=(16, 32, 48, 64))
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    if args.per_glyph < 1 or args.epochs < 1 or args.batch < 2 or args.screens < 0 or args.side < 8:
        parser.error("--per-glyph and --epochs must be at least 1, --batch at least 2, --side at least 8")
    return args


def _data(args, classes):
    from tqdm import tqdm

    from .families import REJECT_FAMILIES, TUNING_FAMILY
    from .glyphs import glyph_samples
    from .rejects import reject_crops, tuning_crops
    from .screens import screen_crops
    from .validation import validation_crops

    print(f"drawing {args.per_glyph} crops of each of {len(classes.names)} glyphs", file=sys.stderr)
    drawn = glyph_samples(list(classes.names), args.per_glyph, args.seed, args.side)
    with tqdm(total=args.screens, desc="training screens", unit="screen", file=sys.stderr) as bar:
        real = screen_crops(args.screens, args.seed, classes, args.side, args.jitter, bar.update).arrays()
    others = (np.zeros((0, args.side, args.side), np.uint8), np.zeros(0, np.int64))
    if args.reject_per_glyph:
        print(f"drawing {args.reject_per_glyph} crops of each glyph of {', '.join(REJECT_FAMILIES)}", file=sys.stderr)
        others = reject_crops(classes, args.reject_per_glyph, args.seed, args.side)
    print(f"drawing the tuning family {TUNING_FAMILY}", file=sys.stderr)
    tuning = tuning_crops(args.tune_per_glyph, args.seed, args.side)
    print("cutting out held-out icons", file=sys.stderr)
    held_out = validation_crops(classes, args.side, args.val_per_screen, args.val_generated, args.seed, args.val_limit)
    return drawn, others, real, [crops.arrays() for crops in held_out], tuning


def _selection_score(epoch: dict) -> float:
    return sum(epoch[part]["top1"] for part in HELD_OUT_PARTS) / len(HELD_OUT_PARTS)


def _shifted(x, rng, most: int = 2):
    """Each crop moved by up to `most` pixels (background comes in at the edges)."""
    import torch

    side = x.shape[-1]
    padded = torch.nn.functional.pad(x, (most, most, most, most))
    out = torch.empty_like(x)
    for i in range(len(x)):
        dy, dx = rng.randrange(2 * most + 1), rng.randrange(2 * most + 1)
        out[i] = padded[i, :, dy : dy + side, dx : dx + side]
    return out


def _probabilities(model, images, batch=512):
    import torch

    model.eval()
    with torch.no_grad():
        out = [
            torch.softmax(model(torch.from_numpy(images[s : s + batch]).float()[:, None] / 255.0), 1).numpy()
            for s in range(0, len(images), batch)
        ]
    model.train()
    return np.concatenate(out) if out else np.zeros((0, 0), np.float32)


def _scores(model, images, classes, confidence: float = 0.5) -> dict:
    """Top-1 accuracy, and as the plugin at its default confidence: the share of crops it would
    label (a glyph, not "not an icon"), and the share of those labelled right."""
    if not len(images):
        return {"top1": 0.0, "labelled": 0.0, "labelled_right": 0.0, "count": 0}
    p = _probabilities(model, images)
    best = p.argmax(1)
    right, labelled = best == classes, (p.max(1) >= confidence) & (best != p.shape[1] - 1)
    return {
        "top1": round(float(right.mean()), 4),
        "labelled": round(float(labelled.mean()), 4),
        "labelled_right": round(float(right[labelled].mean()) if labelled.any() else 0.0, 4),
        "count": int(len(images)),
    }


def _open_set(model, tuning, labels, confidence: float) -> dict:
    """Wrong and right label shares on the tuning family's glyphs at a confidence."""
    from .open_set import decisions, open_set_scores

    crops, right = tuning
    return open_set_scores(decisions(_probabilities(model, crops), labels, confidence), right)


def _confusions(model, images, classes, labels, top: int = 12) -> list[str]:
    if not len(images):
        return []
    best = _probabilities(model, images).argmax(1)
    pairs = collections.Counter(
        (labels[t] or "not an icon", labels[b] or "not an icon") for t, b in zip(classes, best) if t != b
    )
    return [f"{t} -> {b}: {n}" for (t, b), n in pairs.most_common(top)]


def main(argv=None) -> int:
    args = _arguments(argv)
    torch = torch_or_explain()
    if torch is None:
        return 2
    from tqdm import tqdm

    from .classes import icon_classes
    from .export import export_onnx
    from .families import TUNING_FAMILY
    from .model import IconNet
    from .notes import training_notes
    from .open_set import least_confidence

    started = time.time()
    seed_everything(torch, args.seed, args.threads)
    classes = icon_classes()
    labels = classes.labels
    try:
        drawn, others, real, held_out, tuning = _data(args, classes)
    except PeriguruError as error:  # the other icon families missing (qtawesome)
        print(f"error: {error}", file=sys.stderr)
        return 2
    images = np.concatenate((drawn[0], others[0], real[0]))
    targets = np.concatenate((drawn[1], others[1], real[1]))
    counts = {
        "drawn": int(len(drawn[0])),
        "screen_crops": int(len(real[0])),
        "screen_not_an_icon": int((real[1] == classes.background).sum()),
        "drawn_other_families": int(len(others[0])),
        "drawn_not_an_icon": int((others[1] == classes.background).sum()),
        "tuning_family_crops": len(tuning[1]),
        "screens": args.screens,
        "held_out_generated_screens": args.val_generated,
        **{f"held_out_{part}": int(len(crops)) for part, (crops, _) in zip(HELD_OUT_PARTS, held_out)},
    }
    print(json.dumps(counts), file=sys.stderr)

    model = IconNet(len(labels), tuple(args.widths))
    optimiser = torch.optim.AdamW(model.parameters(), lr=args.lr, weight_decay=1e-4)
    steps_per_epoch = len(images) // args.batch
    total = steps_per_epoch * args.epochs
    warmup = min(200, total // 10 + 1)
    schedule = lambda step: (
        (step + 1) / warmup
        if step < warmup
        else 0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * (step - warmup) / max(total - warmup, 1)))
    )
    scheduler = torch.optim.lr_scheduler.LambdaLR(optimiser, schedule)
    criterion = torch.nn.CrossEntropyLoss(label_smoothing=0.05)
    rng = random.Random(args.seed)
    history, best, best_state = [], -1.0, None
    for epoch in range(args.epochs):
        order = list(range(len(images)))
        rng.shuffle(order)
        loss_sum, bar = (
            0.0,
            tqdm(range(steps_per_epoch), desc=f"epoch {epoch + 1}/{args.epochs}", unit="batch", file=sys.stderr),
        )
        for step in bar:
            picked = order[step * args.batch : (step + 1) * args.batch]
            x = _shifted(torch.from_numpy(images[picked]).float()[:, None] / 255.0, rng)
            loss = criterion(model(x), torch.from_numpy(targets[picked]))
            optimiser.zero_grad(set_to_none=True)
            loss.backward()
            optimiser.step()
            scheduler.step()
            loss_sum += float(loss.detach())
            bar.set_postfix(loss=f"{float(loss.detach()):.3f}")
        scores = {part: _scores(model, *crops) for part, crops in zip(HELD_OUT_PARTS, held_out)}
        scores["tuning_family"] = _open_set(model, tuning, labels, 0.5)
        history.append({"epoch": epoch + 1, "loss": round(loss_sum / max(steps_per_epoch, 1), 4), **scores})
        print(json.dumps(history[-1]), file=sys.stderr)
        score = _selection_score(history[-1])
        if score >= best:  # on a tie the later epoch, trained longer at a lower rate
            best, best_state = score, {k: v.clone() for k, v in model.state_dict().items()}

    model.load_state_dict(best_state)
    tuned = least_confidence(_probabilities(model, tuning[0]), labels, tuning[1], args.target_wrong)
    at_tuned = {part: _scores(model, *crops, confidence=tuned) for part, crops in zip(HELD_OUT_PARTS, held_out)}
    at_tuned["tuning_family"] = _open_set(model, tuning, labels, tuned)
    args.out.mkdir(parents=True, exist_ok=True)
    onnx_path = export_onnx(model, args.side, args.out / "icon-classifier.onnx")
    write_labels(args.out / LABELS_FILE, labels)
    best_epoch = max(reversed(history), key=_selection_score)
    command = "python -m periguru.training.icons " + " ".join(argv if argv is not None else sys.argv[1:])
    report = {
        "command": command,
        "seed": args.seed,
        "side": args.side,
        "widths": list(args.widths),
        "epochs": args.epochs,
        "batch": args.batch,
        "lr": args.lr,
        "threads": args.threads,
        "classes": labels,
        "drawn_alike": classes.aliases,
        "samples": counts,
        "validation": "Icon nodes of the ten apps' screens and of generated screens in held-out themes "
        "(periguru.evaluation.held_out.HELD_OUT_THEMES), at their own boxes and at uied's boxes",
        "parameters": sum(p.numel() for p in model.parameters()),
        "best": best_epoch,
        "confidence": tuned,
        "tuning_family": TUNING_FAMILY,
        "target_wrong": args.target_wrong,
        "at_confidence": at_tuned,
        "history": history,
        "confusions": _confusions(model, *(np.concatenate(a) for a in zip(*held_out)), labels),
        "onnx_bytes": onnx_path.stat().st_size,
        "train_minutes": round((time.time() - started) / 60, 1),
        "torch": torch.__version__,
    }
    (args.out / "metrics.json").write_text(json.dumps(report, indent=1) + "\n")
    (args.out / "TRAINING.md").write_text(training_notes(report))
    print(
        json.dumps(
            {
                "onnx": str(onnx_path),
                "epoch": best_epoch["epoch"],
                **{f"held_out_top1_{part}": best_epoch[part]["top1"] for part in HELD_OUT_PARTS},
                "confidence": tuned,
                "train_minutes": report["train_minutes"],
            }
        )
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
