"""Check every label file of the real screens: known classes, boxes inside the picture, no box
twice, sizes that match the pictures, an image and a source for each.

    python scripts/label_check.py [--root DIR] [--reviewed]

Exits 1 and lists every problem, file by file, when there is one.
"""

from __future__ import annotations

import argparse
import sys

from periguru.evaluation.real_screens import LabelError, read_label, read_sources, root


def problems(base, reviewed: bool = False) -> list[str]:
    out = []
    sources = {s.id: s for s in read_sources(base)}
    for path in sorted((base / "labels").glob("*.json")):
        try:
            label = read_label(path)
        except LabelError as exc:
            out.append(str(exc))
            continue
        if path.stem not in sources:
            out.append(f"{path}: no record of its source in sources.json")
        if not (base / label.image).exists():
            out.append(f"{path}: its image {label.image} is not in {base}")
        if reviewed and not label.reviewed:
            out.append(f"{path}: not reviewed yet")
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root")
    parser.add_argument("--reviewed", action="store_true", help="also require every file to be reviewed")
    args = parser.parse_args(argv)
    found = problems(root(args.root), args.reviewed)
    for line in found:
        print(line)
    count = len(list((root(args.root) / "labels").glob("*.json")))
    print(f"{count} label files, {len(found)} problems")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
