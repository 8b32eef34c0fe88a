"""Train the `yolov5` detector on simulated screens and export it to ONNX.

    pip install -e .[train]
    python -m periguru.training.yolo --images 2400 --epochs 24 --seed 0
    python -m periguru.training.yolo --images 800 --epochs 4 --init periguru/perception/yolo/weights/gui-yolov5.onnx

`--varied` is the share of varied screens (launchers, iOS chrome, ads, many fonts and scripts),
`--augment` the paper's augmentations applied to each batch (none, shape, colour, shape+colour),
`--jitter` how often a screen's content is shifted by a few pixels and scaled a little,
`--init` fine-tunes from an exported model (anchors, widths and input from the metrics.json beside it).
Writes <out>/gui-yolov5.onnx, <out>/metrics.json (the command, seed, anchors, per-epoch losses and
the held-out scores) and keeps the best epoch by F1 on validation screens in held-out themes."""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
import time
from pathlib import Path

import numpy as np

from ...perception.yolo import WEIGHTS
from ..shared import seed_everything, torch_or_explain
from .augment import CHOICES, augmented, parse_augment

DEFAULT_OUT = WEIGHTS.parent  # where the `yolov5` detector loads its model


def _arguments(argv):
    parser = argparse.ArgumentParser(prog="python -m periguru.training.yolo", description=__doc__.splitlines()[0])
    parser.add_argument("--images", type=int, default=2400, help="training screens")
    parser.add_argument("--val", type=int, default=120, help="validation screens (held-out themes)")
    parser.add_argument("--epochs", type=int, default=24)
    parser.add_argument("--batch", type=int, default=16)
    parser.add_argument("--lr", type=float, default=3e-3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--input", type=int, nargs=2, default=(320, 704), metavar=("WIDTH", "HEIGHT"))
    parser.add_argument("--widths", type=int, nargs=5, default=(16, 24, 48, 96, 160))
    parser.add_argument("--threads", type=int, default=0, help="torch threads (0: all cores)")
    parser.add_argument(
        "--varied", type=float, default=0.4, help="share of varied screens (0: the apps' and generated only)"
    )
    parser.add_argument("--augment", default="shape+colour", choices=CHOICES, help="the paper's augmentations")
    parser.add_argument("--augment-chance", type=float, default=0.5, help="how often each augmentation is applied")
    parser.add_argument(
        "--jitter", type=float, default=0.5, help="how often the content is shifted and scaled a little (0: never)"
    )
    parser.add_argument(
        "--init", type=Path, default=None, help="fine-tune from this ONNX model (metrics.json beside it)"
    )
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    if any(v % 32 for v in args.input):
        parser.error(f"--input sides must be multiples of 32, got {args.input}")
    if args.images < args.batch or args.epochs < 1:
        parser.error("--images must be at least --batch, and --epochs at least 1")
    if not 0.0 <= args.varied <= 1.0:
        parser.error(f"--varied is a share between 0 and 1, got {args.varied}")
    if args.init is not None and not args.init.exists():
        parser.error(f"--init {args.init}: no such model")
    return args


def _dataset(count: int, seed: int, size, validation: bool, varied: float = 0.0):
    from tqdm import tqdm

    from .data import samples
    from .validation import validation_samples

    source = validation_samples(count, seed, size) if validation else samples(count, seed, size, varied)
    made = list(
        tqdm(
            source,
            total=count,
            desc="validation screens" if validation else "training screens",
            unit="screen",
            file=sys.stderr,
        )
    )
    return np.stack([s.image for s in made]), [s.labels for s in made]


def _batches(images, labels, batch, rng, kinds=frozenset(), chance=0.5, jitter=0.0):
    import torch

    order = list(range(len(images)))
    rng.shuffle(order)
    for start in range(0, len(order) - batch + 1, batch):
        picked = order[start : start + batch]
        changed = [augmented(images[k], labels[k], kinds, rng, chance, jitter) for k in picked]
        x = torch.from_numpy(np.stack([c[0] for c in changed])).permute(0, 3, 1, 2).float() / 255.0
        x = _jittered(x, rng)
        rows = []
        for i, (_, lab) in enumerate(changed):
            if len(lab):
                cxcy = (lab[:, 1:3] + lab[:, 3:5]) / 2
                wh = lab[:, 3:5] - lab[:, 1:3]
                rows.append(np.column_stack((np.full(len(lab), i), lab[:, 0], cxcy, wh)))
        targets = torch.from_numpy(np.concatenate(rows).astype(np.float32)) if rows else torch.zeros(0, 6)
        yield x, targets


def _jittered(x, rng):
    """Colour changes a theme might make: channel order, brightness, contrast."""
    import torch

    for i in range(len(x)):
        if rng.random() < 0.3:
            x[i] = x[i][torch.randperm(3, generator=torch.Generator().manual_seed(rng.randrange(1 << 30)))]
        gain, bias = rng.uniform(0.75, 1.25), rng.uniform(-0.1, 0.1)
        x[i] = ((x[i] - 0.5) * gain + 0.5 + bias).clamp(0, 1)
    return x


def _decoded(model, images, batch=16):
    import torch

    model.eval()
    model.decode = True
    out = []
    with torch.no_grad():
        for start in range(0, len(images), batch):
            x = torch.from_numpy(images[start : start + batch]).permute(0, 3, 1, 2).float() / 255.0
            out.extend(model(x).numpy())
    model.decode = False
    model.train()
    return out


def main(argv=None) -> int:
    args = _arguments(argv)
    torch = torch_or_explain()
    if torch is None:
        return 2
    from tqdm import tqdm

    from ...perception.yolo.classes import CLASSES
    from ...perception.yolo.decode import CONFIDENCE, OVERLAP
    from .anchors import best_possible_recall, fit_anchors
    from .ema import ModelEma
    from .evaluate import detector_scores
    from .export import export_onnx
    from .loss import YoloLoss
    from .model import Yolo
    from .note import training_note

    started = time.time()
    seed_everything(torch, args.seed, args.threads)
    size = tuple(args.input)
    kinds = parse_augment(args.augment)
    shipped = None
    if args.init is not None:
        from .warm_start import shipped_settings

        shipped = shipped_settings(args.init)
        size, args.widths = shipped["input"], shipped["widths"]
    images, labels = _dataset(args.images, args.seed, size, validation=False, varied=args.varied)
    val_images, val_labels = _dataset(args.val, args.seed, size, validation=True)
    wh = np.concatenate([lab[:, 3:5] - lab[:, 1:3] for lab in labels])
    anchors = shipped["anchors"] if shipped else fit_anchors(wh, args.seed)
    bpr = best_possible_recall(wh, anchors)
    print(f"{len(wh)} training boxes; anchors reach {bpr:.3f} of them", file=sys.stderr)

    model = Yolo(len(CLASSES), anchors, tuple(args.widths))
    if shipped:
        from .warm_start import freeze_batch_norm, load_onnx_weights

        load_onnx_weights(model, args.init, size)
        freeze_batch_norm(model)
    else:
        model.init_biases(float(np.mean([len(lab) for lab in labels])), size)
    criterion = YoloLoss(model.anchors, len(CLASSES))
    decay, plain = [], []
    for _name, p in model.named_parameters():
        (decay if p.ndim > 1 else plain).append(p)
    optimiser = torch.optim.AdamW(
        [{"params": decay, "weight_decay": 5e-4}, {"params": plain, "weight_decay": 0.0}],
        lr=args.lr,
        betas=(0.937, 0.999),
    )
    steps_per_epoch = len(images) // args.batch
    total = steps_per_epoch * args.epochs
    warmup = min(max(steps_per_epoch, 100), max(total // 10, 1)) if shipped else max(steps_per_epoch, 100)
    schedule = lambda step: (
        (step + 1) / warmup
        if step < warmup
        else 0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * (step - warmup) / max(total - warmup, 1)))
    )
    scheduler = torch.optim.lr_scheduler.LambdaLR(optimiser, schedule)
    ema = ModelEma(model, tau=max(100, total // 10))
    rng = random.Random(args.seed)
    history, best = [], -1.0
    args.out.mkdir(parents=True, exist_ok=True)
    for epoch in range(args.epochs):
        sums, bar = (
            {"box": 0.0, "obj": 0.0, "cls": 0.0},
            tqdm(
                _batches(images, labels, args.batch, rng, kinds, args.augment_chance, args.jitter),
                total=steps_per_epoch,
                desc=f"epoch {epoch + 1}/{args.epochs}",
                unit="batch",
                file=sys.stderr,
            ),
        )
        for x, targets in bar:
            loss, parts = criterion(model(x), targets)
            optimiser.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 10.0)
            optimiser.step()
            scheduler.step()
            ema.update(model)
            for k in sums:
                sums[k] += parts[k]
            bar.set_postfix({k: f"{v:.3f}" for k, v in parts.items()})
        scores = detector_scores(_decoded(ema.model, val_images), val_labels, CONFIDENCE, OVERLAP)
        if shipped:
            freeze_batch_norm(model)
        history.append({"epoch": epoch + 1, **{k: round(v / steps_per_epoch, 4) for k, v in sums.items()}, **scores})
        print(json.dumps(history[-1]), file=sys.stderr)
        if scores["f1_50"] > best:  # the best epoch so far is written at once: a stopped run keeps it
            best = scores["f1_50"]
            onnx_path = export_onnx(ema.model, size, args.out / "gui-yolov5.onnx")
        best_epoch = max(history, key=lambda h: h["f1_50"])
        report = {
            "command": "python -m periguru.training.yolo " + " ".join(argv if argv is not None else sys.argv[1:]),
            "seed": args.seed,
            "images": args.images,
            "validation_images": args.val,
            "varied": args.varied,
            "augment": args.augment,
            "augment_chance": args.augment_chance,
            "jitter": args.jitter,
            "labels": "upright boxes of warped elements (augment.py)",
            "init": str(args.init) if args.init else None,
            "validation": "held-out themes (periguru.evaluation.held_out.HELD_OUT_THEMES), detector alone",
            "input": list(size),
            "widths": list(args.widths),
            "epochs": args.epochs,
            "batch": args.batch,
            "classes": list(CLASSES),
            "confidence": CONFIDENCE,
            "overlap": OVERLAP,
            "anchors": np.round(anchors, 2).tolist(),
            "anchor_recall": round(bpr, 4),
            "parameters": sum(p.numel() for p in model.parameters()),
            "best": best_epoch,
            "history": history,
            "onnx_bytes": onnx_path.stat().st_size,
            "train_minutes": round((time.time() - started) / 60, 1),
            "torch": torch.__version__,
        }
        (args.out / "metrics.json").write_text(json.dumps(report, indent=1) + "\n")
        (args.out / "TRAINING.md").write_text(training_note(report))

    print(
        json.dumps(
            {
                "onnx": str(onnx_path),
                **{k: best_epoch[k] for k in ("epoch", "precision_50", "recall_50", "f1_50", "class_f1_50")},
                "train_minutes": report["train_minutes"],
            }
        )
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
