"""Detectors alone against the phone's atomic widgets (text, icons, images, buttons, fields, keys,
system-bar contents; not the hints to list grouping), on the perception benchmark's screens in held-out themes: precision / recall /
F1 at IoU 0.5, 0.75 and 0.95, as the paper's detection table, which is printed beside.

    python benchmarks/detector.py --json                  # uied and yolov5
    python benchmarks/detector.py --detectors yolov5 --limit 40
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from perception import samples  # the perception benchmark's screens, next to this file

from periguru.evaluation.held_out import HELD_OUT_THEMES
from periguru.evaluation.scoring import match
from periguru.geometry import Box
from periguru.perception.hints import HINTS
from periguru.perception.yolo.classes import CLASSES
from periguru.plugins import get_registry
from periguru.training.yolo.data import labels_of

THRESHOLDS = (0.5, 0.75, 0.95)
# The paper's YOLOv5 on camera screenshots (best row, shape + colour augmentation): P / R / F1.
PAPER = {"0.5": (0.788, 0.863, 0.824), "0.75": (0.779, 0.849, 0.812), "0.95": (0.799, 0.710, 0.752)}


def _prf(hits: int, predicted: int, truths: int) -> dict:
    p, r = hits / max(predicted, 1), hits / max(truths, 1)
    return {"precision": round(p, 3), "recall": round(r, 3), "f1": round(2 * p * r / max(p + r, 1e-9), 3)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="end with one JSON line (always printed)")
    parser.add_argument("--detectors", nargs="*", default=["uied", "yolov5"])
    parser.add_argument("--themes", nargs="*", default=list(HELD_OUT_THEMES))
    parser.add_argument("--limit", type=int, default=0, help="stop after this many screens")
    args = parser.parse_args(argv)
    registry = get_registry()
    detectors = {name: registry.create("detector", {"name": name}) for name in args.detectors}
    counts = {name: {t: [0, 0, 0] for t in THRESHOLDS} for name in detectors}  # hits, predicted, truths
    times = {name: [] for name in detectors}
    screens = 0
    for _, phone in samples(None, args.themes, 2, (1080, 2340), 0, True):
        image = phone.screenshot()
        truths = [Box(*row[1:5]) for row in labels_of(phone, 1.0).tolist() if CLASSES[int(row[0])] not in HINTS]
        for name, detector in detectors.items():
            start = time.perf_counter()
            found = [e.box for e in detector.detect(image) if e.cls not in HINTS]
            times[name].append((time.perf_counter() - start) * 1000)
            for t in THRESHOLDS:
                c = counts[name][t]
                c[0] += len(match(truths, found, t))
                c[1] += len(found)
                c[2] += len(truths)
        screens += 1
        if args.limit and screens >= args.limit:
            break
    result = {"screens": screens, "paper_yolov5": PAPER}
    for name in detectors:
        result[name] = {str(t): _prf(*counts[name][t]) for t in THRESHOLDS}
        result[name]["latency_ms_p50"] = round(statistics.median(times[name][1:] or times[name]), 1)
    for name in detectors:
        row = "  ".join(
            f"IoU {t}: {v['precision']:.3f} / {v['recall']:.3f} / {v['f1']:.3f}"
            for t, v in result[name].items()
            if t != "latency_ms_p50"
        )
        print(f"{name:8s} {row}  ({result[name]['latency_ms_p50']} ms)", file=sys.stderr)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
