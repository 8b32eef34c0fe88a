"""Small edits to a real screen's label file from the command line, for correcting drafts.

    python scripts/label_edit.py ID del 3 5 9-12        # remove elements (numbers as in the overlay)
    python scripts/label_edit.py ID set 4 cls=TextButton text="Sign in" box=10,20,300,80
    python scripts/label_edit.py ID add Icon 10,20,60,70 [TEXT]
    python scripts/label_edit.py ID tight 4 7           # shrink boxes onto the ink inside them
    python scripts/label_edit.py ID tight all
    python scripts/label_edit.py ID tight 4 step=15     # a fainter edge (default step 40 grey levels)
    python scripts/label_edit.py ID merge 4 5 [TEXT]    # one box around both (text joined by a space)
    python scripts/label_edit.py ID order               # re-sort into reading order
    python scripts/label_edit.py ID reviewed BY         # mark it reviewed by BY

Several edits can be chained with '::'; their numbers all refer to the file as it was before the
command. `order` (or `reviewed`) is best last.
"""

from __future__ import annotations

import sys

import numpy as np
from PIL import Image

from periguru.evaluation.real_screens import Element, read_label, root

INK_STEP = 40
PAD = 2


def indices(words: list[str], count: int) -> list[int]:
    if words == ["all"]:
        return list(range(count))
    out = []
    for w in words:
        a, _, b = w.partition("-")
        out += list(range(int(a), int(b or a) + 1))
    return out


def tightened(pixels: np.ndarray, box: list[float], step: int = INK_STEP) -> list[float]:
    """The box shrunk onto the pixels that differ from its border's colour."""
    x0, y0, x1, y1 = (int(round(v)) for v in box)
    crop = pixels[y0:y1, x0:x1].astype(int)
    if crop.shape[0] < 3 or crop.shape[1] < 3:
        return box
    border = np.concatenate([crop[0], crop[-1], crop[:, 0], crop[:, -1]])
    background = np.median(border, axis=0)
    ink = np.abs(crop - background).max(axis=2) >= step
    ys, xs = np.nonzero(ink)
    if len(xs) == 0:
        return box
    h, w = pixels.shape[:2]
    return [
        max(0, x0 + int(xs.min()) - PAD),
        max(0, y0 + int(ys.min()) - PAD),
        min(w, x0 + int(xs.max()) + 1 + PAD),
        min(h, y0 + int(ys.max()) + 1 + PAD),
    ]


def reading_order(elements: list[Element]) -> list[Element]:
    rows: list[list[Element]] = []
    for e in sorted(elements, key=lambda e: (e.box[1] + e.box[3]) / 2):
        cy = (e.box[1] + e.box[3]) / 2
        if rows:
            first = rows[-1][0]
            if abs(cy - (first.box[1] + first.box[3]) / 2) < max(10, (first.box[3] - first.box[1]) / 2):
                rows[-1].append(e)
                continue
        rows.append([e])
    return [e for row in rows for e in sorted(row, key=lambda e: e.box[0])]


def edit(pixels, label, snapshot: list[Element], words: list[str]) -> None:
    """One edit; its numbers index `snapshot`, the elements as they were before the command."""
    op, rest = words[0], words[1:]
    els = snapshot
    if op == "del":
        drop = {id(els[k]) for k in indices(rest, len(els))}
        label.elements = [e for e in label.elements if id(e) not in drop]
    elif op == "set":
        e = els[int(rest[0])]
        for item in rest[1:]:
            key, _, value = item.partition("=")
            if key == "box":
                e.box = [float(v) for v in value.split(",")]
            elif key in ("cls", "text"):
                setattr(e, key, value)
            else:
                raise SystemExit(f"set takes cls=, text= or box=, not {item!r}")
    elif op == "add":
        label.elements.append(Element(rest[0], [float(v) for v in rest[1].split(",")], " ".join(rest[2:])))
    elif op == "tight":
        step = next((int(w[5:]) for w in rest if w.startswith("step=")), INK_STEP)
        for k in indices([w for w in rest if not w.startswith("step=")], len(els)):
            els[k].box = [float(v) for v in tightened(pixels, els[k].box, step)]
    elif op == "merge":
        a, b = els[int(rest[0])], els[int(rest[1])]
        a.box = [min(a.box[0], b.box[0]), min(a.box[1], b.box[1]), max(a.box[2], b.box[2]), max(a.box[3], b.box[3])]
        a.text = " ".join(rest[2:]) if rest[2:] else " ".join(t for t in (a.text, b.text) if t)
        label.elements = [e for e in label.elements if e is not b]
    elif op == "order":
        label.elements = reading_order(label.elements)
    elif op == "reviewed":
        label.reviewed = True
        label.labelled_by = " ".join(rest) or label.labelled_by
    else:
        raise SystemExit(f"unknown edit {op!r}: del, set, add, tight, merge, order, reviewed")


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2:
        print(__doc__)
        return 2
    base = root()
    path = base / "labels" / f"{argv[0]}.json"
    label = read_label(path)
    pixels = np.asarray(Image.open(base / label.image).convert("RGB"))
    words = argv[1:]
    chunks: list[list[str]] = [[]]
    for w in words:
        if w == "::":
            chunks.append([])
        else:
            chunks[-1].append(w)
    snapshot = list(label.elements)
    for chunk in chunks:
        if chunk:
            edit(pixels, label, snapshot, chunk)
    for e in label.elements:
        e.box = [round(v) for v in e.box]
    path.write_text(label.to_json())
    read_label(path)
    print(f"{argv[0]}: {len(label.elements)} elements")
    return 0


if __name__ == "__main__":
    sys.exit(main())
