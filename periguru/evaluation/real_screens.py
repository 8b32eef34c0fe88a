"""The real-world development set: hand-labelled phone screenshots from public repositories
(data/real_screens, see its README), loaded as (name, image, truths) with the `Truth` records the
simulated phone's screens are scored with.

A label file (labels/<id>.json):

    {"image": "images/<id>.png", "size": [w, h], "platform": "android", "theme": "dark",
     "elements": [{"cls": "Text", "box": [x0, y0, x1, y1], "text": "Settings"}, ...],
     "labelled_by": "...", "reviewed": true}

Elements are listed in their natural reading order; that order is each truth's `rank`.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import PeriguruError
from ..geometry import Box
from .scoring import Truth

DEFAULT_ROOT = Path(__file__).resolve().parents[2] / "data" / "real_screens"
ROOT_VARIABLE = "PERIGURU_REAL_SCREENS"
CLASSES = (
    "Text",
    "Icon",
    "Image",
    "TextButton",
    "EditText",
    "Switch",
    "CheckedTextView",
    "PageIndicator",
    "UpperTaskBar",
)
TEXT_CLASSES = ("Text", "TextButton", "EditText")
PLATFORMS = ("android", "ios")
THEMES = ("light", "dark")
DUPLICATE_IOU = 0.9


class LabelError(PeriguruError):
    """A label file that breaks the set's format; the message names the file and what is wrong."""


@dataclass
class Source:
    id: str
    image: str
    app: str
    platform: str
    theme: str
    repo: str
    commit: str
    path: str
    licence: str
    holder: str
    licence_file: str


@dataclass
class Element:
    cls: str
    box: list[float]
    text: str = ""


@dataclass
class Label:
    image: str
    size: list[int]
    platform: str
    theme: str
    elements: list[Element]
    labelled_by: str = ""
    reviewed: bool = False

    def to_json(self) -> str:
        out = asdict(self)
        lines = ",\n".join("    " + json.dumps(e, ensure_ascii=False) for e in out.pop("elements"))
        head = json.dumps(out, ensure_ascii=False)[:-1]
        return f'{head}, "elements": [\n{lines}\n]}}\n'


def root(path: str | os.PathLike[str] | None = None) -> Path:
    """The set's folder: `path`, else $PERIGURU_REAL_SCREENS, else data/real_screens in the checkout."""
    return Path(path or os.environ.get(ROOT_VARIABLE) or DEFAULT_ROOT)


def read_sources(folder: Path) -> list[Source]:
    path = folder / "sources.json"
    return [Source(**record) for record in json.loads(path.read_text())] if path.exists() else []


def write_sources(folder: Path, sources: list[Source]) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "sources.json").write_text(json.dumps([asdict(s) for s in sources], indent=1) + "\n")
    rows = [
        "# Sources of the real screens",
        "",
        "Generated from sources.json by scripts/label_import.py. Each picture is the repository's own",
        "file at that commit, scaled down to at most 1080 px wide.",
        "",
        "| id | app | platform | theme | repository | commit | path | licence | holder |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    rows += [
        f"| {s.id} | {s.app} | {s.platform} | {s.theme} | {s.repo} | {s.commit[:12]} | {s.path} | {s.licence} | {s.holder} |"
        for s in sources
    ]
    (folder / "SOURCES.md").write_text("\n".join(rows) + "\n")


def label_problems(data: dict[str, Any], image_size: tuple[int, int] | None = None) -> list[str]:
    """What is wrong with a label file's content (empty when nothing is)."""
    problems = []
    for key in ("image", "size", "platform", "theme", "elements"):
        if key not in data:
            problems.append(f"no {key!r}")
    if problems:
        return problems
    size = data["size"]
    if not (isinstance(size, list) and len(size) == 2 and all(isinstance(v, int) and v > 0 for v in size)):
        return [f"size {size!r} is not [width, height] in pixels"]
    if image_size is not None and tuple(size) != tuple(image_size):
        problems.append(f"size {size} but the image is {list(image_size)}")
    if data["platform"] not in PLATFORMS:
        problems.append(f"platform {data['platform']!r} is not one of {', '.join(PLATFORMS)}")
    if data["theme"] not in THEMES:
        problems.append(f"theme {data['theme']!r} is not one of {', '.join(THEMES)}")
    boxes: list[tuple[int, Box]] = []
    w, h = size
    for k, element in enumerate(data["elements"]):
        where = f"element {k}"
        if element.get("cls") not in CLASSES:
            problems.append(f"{where}: class {element.get('cls')!r} is not one of {', '.join(CLASSES)}")
        box = element.get("box")
        if not (isinstance(box, list) and len(box) == 4 and all(isinstance(v, (int, float)) for v in box)):
            problems.append(f"{where}: box {box!r} is not [x0, y0, x1, y1]")
            continue
        x0, y0, x1, y1 = box
        if not (0 <= x0 < x1 <= w and 0 <= y0 < y1 <= h):
            problems.append(f"{where}: box {box} is not inside the {w}x{h} image with x0 < x1, y0 < y1")
            continue
        if not isinstance(element.get("text", ""), str):
            problems.append(f"{where}: text is not a string")
        b = Box(*box)
        for j, other in boxes:
            if b.iou(other) >= DUPLICATE_IOU:
                problems.append(f"{where}: the same box as element {j} (IoU {b.iou(other):.2f})")
        boxes.append((k, b))
    return problems


def read_label(path: Path, check_image: bool = True) -> Label:
    """A label file, checked; LabelError lists every problem."""
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise LabelError(f"{path}: cannot be read as JSON ({exc})") from None
    image_size = None
    if check_image and isinstance(data, dict) and "image" in data:
        image = path.parent.parent / data["image"]
        if image.exists():
            from PIL import Image

            with Image.open(image) as picture:
                image_size = picture.size
    problems = label_problems(data, image_size) if isinstance(data, dict) else ["not a JSON object"]
    if problems:
        raise LabelError(f"{path}: " + "; ".join(problems))
    elements = [Element(e["cls"], [float(v) for v in e["box"]], e.get("text", "")) for e in data["elements"]]
    return Label(
        data["image"],
        list(data["size"]),
        data["platform"],
        data["theme"],
        elements,
        data.get("labelled_by", ""),
        bool(data.get("reviewed", False)),
    )


def truths(label: Label) -> list[Truth]:
    return [Truth(e.cls, Box(*e.box), e.text, rank=k) for k, e in enumerate(label.elements)]


def screens(
    folder: str | os.PathLike[str] | None = None, reviewed_only: bool = True, ids: list[str] | None = None
) -> Iterator[tuple[str, np.ndarray, list[Truth]]]:
    """(name, RGB image, truths) for each labelled screen, in name order; screens whose labels are
    not reviewed yet are left out unless `reviewed_only` is False."""
    from ..perception.image_checks import read_image_file

    base = root(folder)
    labels = sorted((base / "labels").glob("*.json"))
    if not labels:
        raise LabelError(
            f"no label files in {base / 'labels'}: point --real-root or ${ROOT_VARIABLE} at the real screens' folder"
        )
    for path in labels:
        name = path.stem
        if ids and name not in ids:
            continue
        label = read_label(path)
        if reviewed_only and not label.reviewed:
            continue
        image_path = base / label.image
        if not image_path.exists():
            raise LabelError(
                f"{path}: its image {image_path} is missing; the pictures are not kept in git "
                f"(see {base / 'README.md'}): put them there or point ${ROOT_VARIABLE} at a copy"
            )
        yield name, read_image_file(image_path), truths(label)
