"""The labelling scripts on a set made here: editing a label file by numbers, shrinking a box onto
its ink, the overlay pictures, and (slow) a draft from the detectors and the OCR."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from PIL import Image, ImageDraw

from periguru.evaluation.real_screens import Label, Source, read_label, write_sources

REPO = Path(__file__).resolve().parents[2]


def made_set(root: Path) -> Path:
    """One 200x300 screen: a dark bar with a white square 'icon' at (20..40, 20..40) and a black
    block of 'text' at (60..150, 100..115), labelled loosely."""
    picture = Image.new("RGB", (200, 300), (255, 255, 255))
    draw = ImageDraw.Draw(picture)
    draw.rectangle((0, 0, 199, 60), fill=(30, 30, 30))
    draw.rectangle((20, 20, 39, 39), fill=(250, 250, 250))
    draw.rectangle((60, 100, 149, 114), fill=(0, 0, 0))
    (root / "images").mkdir(parents=True)
    (root / "labels").mkdir()
    picture.save(root / "images" / "s.png")
    write_sources(
        root, [Source("s", "images/s.png", "App", "android", "light", "o/r", "0" * 40, "p.png", "MIT", "Me", "l")]
    )
    elements = [
        {"cls": "Text", "box": [50, 90, 160, 125], "text": "Hello"},
        {"cls": "Icon", "box": [10, 10, 50, 50], "text": ""},
        {"cls": "Text", "box": [50, 130, 100, 150], "text": "a"},
        {"cls": "Text", "box": [110, 130, 160, 150], "text": "b"},
    ]
    data = {"image": "images/s.png", "size": [200, 300], "platform": "android", "theme": "light"}
    (root / "labels" / "s.json").write_text(json.dumps({**data, "elements": elements, "reviewed": False}))
    return root / "labels" / "s.json"


def run(script: str, root: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PERIGURU_REAL_SCREENS": str(root)}
    return subprocess.run(
        [sys.executable, str(REPO / "scripts" / script), *args], capture_output=True, text=True, env=env, timeout=300
    )


def test_edits_by_number_all_refer_to_the_file_as_it_was(tmp_path):
    path = made_set(tmp_path)
    done = run(
        "label_edit.py",
        tmp_path,
        "s",
        *("tight", "0", "1", "::", "merge", "2", "3", "::", "set", "1", "cls=TextButton", "text=Go"),
        *("::", "add", "Image", "0,200,200,300", "::", "del", "0", "::", "order", "::", "reviewed", "tester"),
    )
    assert done.returncode == 0, done.stderr
    label = read_label(path)
    assert label.reviewed and label.labelled_by == "tester"
    assert [(e.cls, e.box, e.text) for e in label.elements] == [
        ("TextButton", [18, 18, 42, 42], "Go"),  # the white square, 2 px of margin
        ("Text", [50, 130, 160, 150], "a b"),
        ("Image", [0, 200, 200, 300], ""),
    ]


def test_an_unknown_edit_says_which_edits_there_are(tmp_path):
    made_set(tmp_path)
    done = run("label_edit.py", tmp_path, "s", "grow", "1")
    assert done.returncode != 0 and "del, set, add, tight, merge, order, reviewed" in done.stderr


def test_the_overlay_is_the_screen_with_its_boxes_and_zoomed_bands(tmp_path):
    made_set(tmp_path)
    done = run("label_overlay.py", tmp_path, "s", "--root", str(tmp_path), "--bands", "2")
    assert done.returncode == 0, done.stderr
    whole = Image.open(tmp_path / "overlays" / "s.png")
    assert whole.size == (200, 300)
    assert whole.getpixel((50, 110)) != (255, 255, 255)  # the Text box's outline is drawn
    bands = [Image.open(tmp_path / "overlays" / f"s-{k}.png") for k in range(2)]
    assert all(b.width == 1000 for b in bands)  # zoomed to 1000 px wide


@pytest.mark.slow
def test_a_draft_pools_the_detectors_and_the_ocr_on_a_simulated_screenshot(tmp_path):
    from periguru.sim.runtime.phone import Phone

    phone = Phone("chirp", theme="light", size=(540, 1170), seed=0)
    (tmp_path / "images").mkdir()
    Image.fromarray(phone.screenshot()).save(tmp_path / "images" / "chirp.png")
    source = Source("chirp", "images/chirp.png", "chirp", "android", "light", "o/r", "0" * 40, "p", "MIT", "Me", "l")
    write_sources(tmp_path, [source])
    done = run("label_draft.py", tmp_path, "--root", str(tmp_path))
    assert done.returncode == 0, done.stderr
    label: Label = read_label(tmp_path / "labels" / "chirp.json")
    assert not label.reviewed and label.labelled_by.startswith("draft")
    texts = " ".join(e.text for e in label.elements if e.cls == "Text")
    assert "chirp" in texts.casefold() and "Perseid" in texts
    assert {"Text", "Icon"} <= {e.cls for e in label.elements}
    assert all(e.box[1] >= 30 for e in label.elements)  # nothing in the status bar
