"""What `periguru perceive` prints and writes for one picture: the screen document the LLM sees, one
line per element, or a JSON record; the annotated picture is the recorder's (annotate.draw_elements),
with the boxes coloured by class instead of by depth."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from .annotate import PALETTE, draw_elements
from .elements import Element
from .screen import Screen

FORMATS = ("document", "labels", "json")
CLASS_COLOURS: dict[str, tuple[int, int, int]] = {  # bright enough on light and dark screens
    "Text": (0, 110, 200),
    "Icon": (230, 25, 75),
    "Image": (60, 160, 60),
    "TextButton": (245, 130, 48),
    "EditText": (145, 30, 180),
    "CheckedTextView": (0, 150, 150),
    "Switch": (200, 60, 160),
    "PageIndicator": (128, 128, 0),
    "List": (230, 190, 0),
    "ListItem": (160, 160, 160),
    "UpperTaskBar": (170, 110, 40),
    "Keyboard": (170, 110, 40),
    "Modal": (170, 110, 40),
    "Drawer": (170, 110, 40),
}


def class_colour(element: Element, depth: int) -> tuple[int, int, int]:
    """The same colour for a class on every picture; a class not in the table gets one by its name."""
    known = CLASS_COLOURS.get(element.cls)
    return known if known else PALETTE[sum(map(ord, element.cls)) % len(PALETTE)]


def _walk_with_depth(elements: list[Element], depth: int = 0) -> Iterator[tuple[Element, int]]:
    for element in elements:
        yield element, depth
        yield from _walk_with_depth(element.children, depth + 1)


def element_lines(screen: Screen) -> str:
    """`  id Class          x0,y0,x1,y1  "text or icon label"`, children indented under their parent."""
    lines = []
    for element, depth in _walk_with_depth(screen.elements):
        x0, y0, x1, y1 = element.box.rounded()
        content = f"  {json.dumps(element.content, ensure_ascii=False)}" if element.content else ""
        lines.append(f"{'  ' * depth}{element.id:>3} {element.cls:<15} {x0},{y0},{x1},{y1}{content}")
    return "\n".join(lines) if lines else "(nothing was recognised on the screen)"


def screen_record(picture: Path, screen: Screen, document: str) -> dict[str, Any]:
    """The machine-readable result: the picture, the element tree, the reading order, the timings
    (ms per stage) and the document text."""
    data = screen.to_dict()
    data["elements"] = [_rounded(e) for e in data["elements"]]
    data["timings"] = {stage: round(ms, 1) for stage, ms in data["timings"].items()}
    return {"image": str(picture), **data, "document": document}


def _rounded(element: dict[str, Any]) -> dict[str, Any]:
    """Boxes to a tenth of a pixel (what a box is worth), children too."""
    element["box"] = [round(float(v), 1) for v in element["box"]]
    for child in element.get("children", []):
        _rounded(child)
    return element


def rendered(fmt: str, screen: Screen, record: dict[str, Any]) -> str:
    if fmt == "json":
        return json.dumps(record, ensure_ascii=False)
    if fmt == "labels":
        return element_lines(screen)
    return str(record["document"])


def write_files(folder: Path, stem: str, screen: Screen, record: dict[str, Any]) -> tuple[Path, Path]:
    """folder/<stem>.png (the screen with numbered boxes coloured by class) and folder/<stem>.json."""
    assert screen.image is not None
    folder.mkdir(parents=True, exist_ok=True)
    picture, data = folder / f"{stem}.png", folder / f"{stem}.json"
    annotated = draw_elements(np.asarray(screen.image), screen.elements, colour_of=class_colour)
    Image.fromarray(annotated).save(picture)
    data.write_text(json.dumps(record, ensure_ascii=False, indent=1))
    return picture, data
