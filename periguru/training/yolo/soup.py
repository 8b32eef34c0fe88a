"""A model between two exports of the same network: every weight the mix (1 - w) * A + w * B (as
WiSE-FT mixes a model with its fine-tune). Both must be the same layout, one fine-tuned from the
other (`--init`), so that their weights lie in one basin; the mix often keeps most of what the
fine-tune gained while losing less of what the first model did well.

    python -m periguru.training.yolo.soup periguru/perception/yolo/weights/gui-yolov5.onnx \\
        /tmp/tuned/gui-yolov5.onnx --weight 0.5 --out /tmp/soup/gui-yolov5.onnx

Writes the mixed ONNX model and a metrics.json beside it (A's settings: anchors, widths, input, and
the mix), so that it can be fine-tuned again with `--init`."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def mixed(first: Path, second: Path, weight: float):
    """The ONNX model of `first` with each weight replaced by (1 - weight) * first's + weight * second's."""
    import onnx
    from onnx import numpy_helper

    a, b = onnx.load(str(first)), onnx.load(str(second))
    theirs = {i.name: numpy_helper.to_array(i) for i in b.graph.initializer}
    for init in a.graph.initializer:
        ours = numpy_helper.to_array(init)
        other = theirs.get(init.name)
        if other is None or other.shape != ours.shape:
            raise ValueError(
                f"{second} is not the same network as {first}: weight {init.name!r} "
                f"{'is missing' if other is None else f'has shape {other.shape}, not {ours.shape}'}"
            )
        init.CopyFrom(numpy_helper.from_array(((1 - weight) * ours + weight * other).astype(ours.dtype), init.name))
    return a


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m periguru.training.yolo.soup", description=__doc__.splitlines()[0])
    parser.add_argument("first", type=Path)
    parser.add_argument("second", type=Path)
    parser.add_argument("--weight", type=float, required=True, help="share of the second model (0..1)")
    parser.add_argument("--out", type=Path, required=True, help="the mixed model's .onnx path")
    args = parser.parse_args(argv)
    if not 0.0 <= args.weight <= 1.0:
        parser.error(f"--weight is a share between 0 and 1, got {args.weight}")
    for path in (args.first, args.second):
        if not path.exists():
            parser.error(f"{path}: no such model")
    import onnx

    model = mixed(args.first, args.second, args.weight)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    onnx.save(model, str(args.out))
    settings = args.first.parent / "metrics.json"
    report = json.loads(settings.read_text()) if settings.exists() else {}
    keep = {k: report[k] for k in ("input", "widths", "anchors", "classes", "confidence", "overlap") if k in report}
    note = {
        "command": "python -m periguru.training.yolo.soup " + " ".join(argv if argv is not None else sys.argv[1:]),
        "mix": {"first": str(args.first), "second": str(args.second), "weight": args.weight},
        **keep,
    }
    (args.out.parent / "metrics.json").write_text(json.dumps(note, indent=1) + "\n")
    print(json.dumps({"onnx": str(args.out), "weight": args.weight}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
