"""Pictures for checking a real screen's labels by eye.

    python scripts/label_overlay.py markor-files [more ids] [--bands 4]

Writes data/real_screens/overlays/<id>.png (the whole screen, every labelled box numbered as in
the label file and coloured by class) and <id>-<k>.png: the screen cut into horizontal bands,
each shown at least 1000 px wide, so that small icons and their numbers can be read.
"""

from __future__ import annotations

import argparse
import json
import sys

from PIL import Image, ImageDraw

from periguru.annotate import label_font
from periguru.evaluation.real_screens import root

COLOURS = {
    "Text": (230, 25, 75),
    "Icon": (60, 180, 75),
    "Image": (0, 130, 200),
    "TextButton": (245, 130, 48),
    "EditText": (145, 30, 180),
    "Switch": (240, 50, 230),
    "CheckedTextView": (128, 128, 0),
    "PageIndicator": (0, 128, 128),
    "UpperTaskBar": (70, 70, 70),
}
LEGEND = "  ".join(COLOURS)


def drawn(image: Image.Image, elements: list[dict], scale: float) -> Image.Image:
    out = image.convert("RGB").resize((round(image.width * scale), round(image.height * scale)))
    draw = ImageDraw.Draw(out)
    small = label_font(max(11, round(13 * scale**0.5)))
    for k, e in enumerate(elements):
        colour = COLOURS.get(e["cls"], (0, 0, 0))
        x0, y0, x1, y1 = (v * scale for v in e["box"])
        draw.rectangle((x0, y0, x1, y1), outline=colour, width=2)
        tag = str(k)
        w = draw.textlength(tag, font=small)
        tx, ty = x0, max(0, y0 - small.size - 1)
        draw.rectangle((tx, ty, tx + w + 2, ty + small.size + 1), fill=colour)
        draw.text((tx + 1, ty), tag, fill="white", font=small)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ids", nargs="+")
    parser.add_argument("--root")
    parser.add_argument("--bands", type=int, default=0, help="bands to cut the screen into (default: by height)")
    args = parser.parse_args(argv)
    base = root(args.root)
    out_dir = base / "overlays"
    out_dir.mkdir(exist_ok=True)
    for screen_id in args.ids:
        label = json.loads((base / "labels" / f"{screen_id}.json").read_text())
        image = Image.open(base / label["image"])
        elements = label["elements"]
        whole = drawn(image, elements, 1.0)
        whole.save(out_dir / f"{screen_id}.png")
        scale = max(1.0, 1000 / image.width)
        bands = args.bands or max(2, round(image.height * scale / 650))
        zoomed = drawn(image, elements, scale)
        step = zoomed.height / bands
        for k in range(bands):
            top, bottom = round(max(0, k * step - 30)), round(min(zoomed.height, (k + 1) * step + 30))
            zoomed.crop((0, top, zoomed.width, bottom)).save(out_dir / f"{screen_id}-{k}.png")
        print(f"{screen_id}: {out_dir / screen_id}.png and {bands} bands; {LEGEND}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
