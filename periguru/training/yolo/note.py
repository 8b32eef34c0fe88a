"""TRAINING.md beside the weights: how they were made and what they reached, from metrics.json."""

from __future__ import annotations


def _data(report: dict) -> str:
    varied = report.get("varied", 0.0)
    apps = """half the ten apps' screens (as
  they open, scrolled, with the keyboard up, an item opened), half procedurally generated screens, each in
  a random training theme at 1080x2340 or 720x1600"""
    if not varied:
        return f"{report['images']} screens, {apps}"
    return f"""{report["images"]} screens: a share {varied:g} varied screens
  (`periguru/sim/layout/varied`: launcher home screens with app icons and widgets, procedural
  wallpapers, iOS and Android bars and controls, ads, pictures, screenshots inside screens, many font
  families and scripts, at real phones' sizes); of the rest {apps}"""


def _training(report: dict) -> str:
    augment = report.get("augment", "none")
    init = report.get("init")
    start = f"fine-tuned from `{init}` (batch norm frozen), " if init else ""
    shown = "" if augment == "none" else f"; the paper's augmentations `{augment}` on every batch (`augment.py`)"
    return f"{start}AdamW, {report['epochs']} epochs of batch {report['batch']}, warm-up then cosine, weight EMA{shown}"


def training_note(report: dict) -> str:
    best = report["best"]
    return f"""# The `yolov5` detector's weights

`gui-yolov5.onnx` was trained on this project's simulated phone, on {report["train_minutes"]} minutes of CPU
(torch {report["torch"]}), with:

```bash
pip install -e .[train]
{report["command"]}
```

- Data: `periguru/training/yolo/data.py` — {_data(report)}; seed {report["seed"]}. Labels: the ground truth's atomic
  widgets ({", ".join(report["classes"])}); a `Key` is reported as `TextButton`.
- Model: `train/model.py`, YOLOv5 v6 layout (C3, SPPF, PAN, 3 anchor heads), widths {report["widths"]},
  {report["parameters"]:,} parameters, input {report["input"][0]}x{report["input"][1]} (letterboxed), anchors
  k-means-fitted to the training boxes (they reach {report["anchor_recall"]:.3f} of them).
- Training: {_training(report)};
  the epoch kept is the best by F1 on {report["validation_images"]} validation screens in held-out themes.

Reached (epoch {best["epoch"]}, {report["validation"]}, confidence {report["confidence"]}): precision {best["precision_50"]:.3f},
recall {best["recall_50"]:.3f}, F1 {best["f1_50"]:.3f} at IoU 0.5 ({best["class_f1_50"]:.3f} with the class
right). Per-epoch losses and scores: `metrics.json`. Whole-pipeline figures: `benchmarks/perception.py
--detector yolov5`, `benchmarks/detector.py`.
"""
