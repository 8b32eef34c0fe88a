"""labels.json beside the classifier's model: for each output, in order, the glyph's name and what a
screen reader says for it ("" and "" for "not an icon"), so that the runtime labeller needs nothing of
the simulator. The trainer writes it; for a label file that lists only glyph names (written before
the spoken names were shipped), this adds them:

    python -m periguru.training.icons.labels [path/to/labels.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ...perception.icons import WEIGHTS, read_labels
from ...sim.render.icons import spoken_name


def label_entries(glyphs: list[str]) -> list[dict[str, str]]:
    return [{"glyph": glyph, "spoken": spoken_name(glyph) if glyph else ""} for glyph in glyphs]


def write_labels(path: Path, glyphs: list[str]) -> Path:
    """One class a line, in output order."""
    lines = ",\n".join(json.dumps(entry, ensure_ascii=False) for entry in label_entries(glyphs))
    path.write_text(f"[\n{lines}\n]\n", encoding="utf-8")
    return path


def glyphs_of(raw) -> list[str]:
    """The glyph names of a label file in either form: a list of names, or of {"glyph", "spoken"}."""
    if isinstance(raw, list) and all(isinstance(item, str) for item in raw):
        return raw
    if isinstance(raw, list) and all(isinstance(item, dict) and isinstance(item.get("glyph"), str) for item in raw):
        return [item["glyph"] for item in raw]
    raise SystemExit('a label file is a JSON list of glyph names or of {"glyph": ..., "spoken": ...} objects')


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m periguru.training.icons.labels", description=__doc__.splitlines()[0]
    )
    parser.add_argument("path", nargs="?", type=Path, default=WEIGHTS.with_name("labels.json"))
    args = parser.parse_args(argv)
    glyphs = glyphs_of(json.loads(args.path.read_text(encoding="utf-8")))
    write_labels(args.path, glyphs)
    read_labels(args.path)  # what the labeller will read
    print(f"{args.path}: {len(glyphs)} classes with their spoken names", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
