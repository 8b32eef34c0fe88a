"""Draft label files for real screens from what the current detectors and the OCR find.

    python scripts/label_draft.py                  # every screen without a label file
    python scripts/label_draft.py markor-files --force

The boxes of `uied`, `yolov5` and `rapidocr` are pooled: OCR lines become Text with their reading,
a detector box that covers the same place as one already kept (IoU >= 0.6) is dropped (OCR first,
then yolov5, then uied), and nothing is kept inside the status bar or the navigation bar. A draft
is only a start (`reviewed: false`): correct it by eye with scripts/label_overlay.py.
"""

from __future__ import annotations

import argparse
import sys

from periguru.evaluation.real_screens import CLASSES, Element, Label, read_sources, root
from periguru.perception.chrome import nav_bar_top, status_bar_bottom
from periguru.perception.image_checks import read_image_file
from periguru.plugins import get_registry

SAME_PLACE_IOU = 0.6
MIN_SIDE = 6


def covered(e, kept: list, texts: list) -> bool:
    """Already there: the same place as a kept box, a detector's box mostly inside a line of text,
    or a box mostly inside a kept icon."""
    for k in kept:
        if e.box.iou(k.box) >= SAME_PLACE_IOU:
            return True
        inside = e.box.intersection(k.box) / e.box.area
        if k in texts and inside >= 0.5:
            return True
        if k.cls == "Icon" and e.cls in ("Icon", "Text") and inside >= 0.8:
            return True
    return False


def pooled(found: list[list], texts: list) -> list:
    """Elements of several sources, first source first; a later one covering a kept one is dropped."""
    kept: list = []
    for elements in found:
        for e in elements:
            if min(e.box.width, e.box.height) >= MIN_SIDE and not covered(e, kept, texts):
                kept.append(e)
    return kept


def reading_order(elements: list) -> list:
    """Top to bottom in rows (centres within half a line of each other), left to right in a row."""
    rows: list[list] = []
    for e in sorted(elements, key=lambda e: e.box.center.y):
        if rows and abs(e.box.center.y - rows[-1][0].box.center.y) < max(12, rows[-1][0].box.height / 2):
            rows[-1].append(e)
        else:
            rows.append([e])
    return [e for row in rows for e in sorted(row, key=lambda e: e.box.x0)]


def draft(image, stages) -> list[Element]:
    ocr, yolo, uied = (stage.read(image) if i == 0 else stage.detect(image) for i, stage in enumerate(stages))
    size = (image.shape[1], image.shape[0])
    top, bottom = status_bar_bottom(uied + ocr, size), nav_bar_top(uied, size)
    texts = [e for e in ocr if e.text.strip()]
    kept = [e for e in pooled([texts, yolo, uied], texts) if top < e.box.center.y < bottom]
    out = []
    for e in reading_order(kept):
        cls = "Text" if e in texts else e.cls
        if cls == "Text" and e not in texts:
            continue  # a detector's Text box with no reading in it
        if cls not in CLASSES:
            continue
        b = e.box
        x0, y0 = max(0, round(b.x0)), max(0, round(b.y0))
        x1, y1 = min(size[0], round(b.x1)), min(size[1], round(b.y1))
        if x1 > x0 and y1 > y0:
            out.append(Element(cls, [x0, y0, x1, y1], e.text or ""))
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ids", nargs="*", help="screen ids (default: every screen without a label file)")
    parser.add_argument("--root", help="the set's folder (default data/real_screens)")
    parser.add_argument("--force", action="store_true", help="overwrite an existing label file")
    args = parser.parse_args(argv)
    base = root(args.root)
    registry = get_registry()
    stages = (
        registry.create("ocr", {"name": "rapidocr"}),
        registry.create("detector", {"name": "yolov5"}),
        registry.create("detector", {"name": "uied"}),
    )
    for source in read_sources(base):
        path = base / "labels" / f"{source.id}.json"
        if (args.ids and source.id not in args.ids) or (path.exists() and not args.force):
            continue
        image = read_image_file(base / source.image)
        elements = draft(image, stages)
        label = Label(
            source.image,
            [int(image.shape[1]), int(image.shape[0])],
            source.platform,
            source.theme,
            elements,
            "draft: uied+yolov5+rapidocr",
            False,
        )
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(label.to_json())
        print(f"{source.id}: {len(elements)} elements drafted", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
