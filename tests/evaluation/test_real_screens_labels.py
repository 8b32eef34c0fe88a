"""The real screens' label files as committed, the loader on them, and the checker rejecting bad
files. The pictures are not in git (see data/real_screens/README.md): the tests that need them
skip where they are absent."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from periguru.evaluation import real_screens
from periguru.evaluation.real_screens import CLASSES, LabelError, read_label, read_sources
from periguru.evaluation.scoring import Truth

REPO = Path(__file__).resolve().parents[2]
ROOT = REPO / "data" / "real_screens"
LABELS = sorted((ROOT / "labels").glob("*.json"))
HAVE_IMAGES = all((ROOT / read_label(p, check_image=False).image).exists() for p in LABELS)
needs_images = pytest.mark.skipif(not HAVE_IMAGES, reason="the real screens' pictures are not on this machine")


def test_every_committed_label_file_is_valid_and_has_a_source():
    sources = {s.id: s for s in read_sources(ROOT)}
    assert len(LABELS) >= 48
    for path in LABELS:
        label = read_label(path, check_image=False)
        assert path.stem in sources, path
        source = sources[path.stem]
        assert label.image == source.image
        assert source.licence in ("MIT", "Apache-2.0", "BSD-3-Clause")
        assert source.platform == label.platform and source.theme == label.theme
    platforms = {read_label(p, check_image=False).platform for p in LABELS}
    themes = {read_label(p, check_image=False).theme for p in LABELS}
    assert platforms == {"android", "ios"} and themes == {"light", "dark"}
    assert len({s.app for s in sources.values()}) >= 20


@needs_images
def test_the_loader_gives_each_reviewed_screen_as_an_rgb_picture_with_truths_inside_it():
    loaded = list(real_screens.screens(ROOT))
    reviewed = [p for p in LABELS if read_label(p).reviewed]
    assert [name for name, _, _ in loaded] == [p.stem for p in reviewed]
    for _name, image, truths in loaded:
        assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
        height, width = image.shape[:2]
        assert truths and all(isinstance(t, Truth) and t.cls in CLASSES for t in truths)
        assert all(0 <= t.box.x0 < t.box.x1 <= width and 0 <= t.box.y0 < t.box.y1 <= height for t in truths)
        assert [t.rank for t in truths] == list(range(len(truths)))


@needs_images
def test_the_checker_passes_the_committed_set():
    run = subprocess.run([sys.executable, str(REPO / "scripts" / "label_check.py")], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout
    assert "0 problems" in run.stdout


def write_screen(root: Path, name: str, elements: list[dict], size=(120, 200), **fields) -> Path:
    (root / "images").mkdir(parents=True, exist_ok=True)
    (root / "labels").mkdir(parents=True, exist_ok=True)
    Image.new("RGB", size, (250, 250, 250)).save(root / "images" / f"{name}.png")
    data = {"image": f"images/{name}.png", "size": list(size), "platform": "android", "theme": "light"}
    data.update(elements=elements, reviewed=True, **fields)
    path = root / "labels" / f"{name}.json"
    path.write_text(json.dumps(data))
    return path


@pytest.mark.parametrize(
    "elements, fields, says",
    [
        ([{"cls": "Button", "box": [1, 1, 20, 20]}], {}, "class 'Button'"),
        ([{"cls": "Icon", "box": [100, 10, 130, 30]}], {}, "not inside the 120x200 image"),
        ([{"cls": "Icon", "box": [30, 10, 20, 30]}], {}, "not inside"),
        ([{"cls": "Icon", "box": [10, 10, 40]}], {}, "is not [x0, y0, x1, y1]"),
        (
            [{"cls": "Text", "box": [10, 10, 60, 30], "text": "a"}, {"cls": "Text", "box": [10, 10, 60, 31]}],
            {},
            "same box",
        ),
        ([], {"theme": "sepia"}, "theme 'sepia'"),
        ([], {"size": [100, 200]}, "but the image is [120, 200]"),
    ],
)
def test_the_checker_rejects_a_bad_label_file_and_says_why(tmp_path, elements, fields, says):
    path = write_screen(tmp_path, "bad", elements, **{k: v for k, v in fields.items() if k != "size"})
    if "size" in fields:
        data = json.loads(path.read_text())
        data["size"] = fields["size"]
        path.write_text(json.dumps(data))
    with pytest.raises(LabelError) as caught:
        read_label(path)
    assert str(path) in str(caught.value) and says in str(caught.value)
    run = subprocess.run(
        [sys.executable, str(REPO / "scripts" / "label_check.py"), "--root", str(tmp_path)],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 1 and says in run.stdout


def test_a_screen_whose_picture_is_missing_is_named_with_what_to_do(tmp_path):
    write_screen(tmp_path, "gone", [{"cls": "Icon", "box": [1, 1, 20, 20]}])
    (tmp_path / "images" / "gone.png").unlink()
    with pytest.raises(LabelError, match="images/gone.png is missing.*PERIGURU_REAL_SCREENS"):
        list(real_screens.screens(tmp_path))


def test_unreviewed_drafts_are_left_out_unless_asked_for(tmp_path):
    write_screen(tmp_path, "done", [{"cls": "Icon", "box": [1, 1, 20, 20]}])
    draft = write_screen(tmp_path, "draft", [{"cls": "Text", "box": [5, 5, 60, 20], "text": "Hi"}])
    data = json.loads(draft.read_text())
    data["reviewed"] = False
    draft.write_text(json.dumps(data))
    assert [name for name, _, _ in real_screens.screens(tmp_path)] == ["done"]
    everything = list(real_screens.screens(tmp_path, reviewed_only=False))
    assert [name for name, _, _ in everything] == ["done", "draft"]
    assert everything[1][2][0].text == "Hi"
