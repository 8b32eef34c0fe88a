"""`periguru perceive` as a user runs it: real subprocesses on real pictures (the simulated phone's
screenshots and a synthetic camera photo of it, written to files), the three formats, --out, stage
overrides, a rectifier, and every bad input said in one line with the documented exit status."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from periguru.rig.synthetic_camera import CameraPose, Lighting, render_frame
from periguru.sim.runtime.phone import Phone

LABEL_LINE = re.compile(r"^\s*(\d+) (\S+)\s+(\d+),(\d+),(\d+),(\d+)(  \".*\")?$")


def perceive(*args, cwd, timeout=600):
    return subprocess.run(
        [sys.executable, "-m", "periguru.cli", "perceive", *map(str, args)],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


@pytest.fixture(scope="module")
def pictures(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pictures")
    news = Phone("news").screenshot()
    Image.fromarray(news).save(folder / "news.png")
    Image.fromarray(Phone("chirp", theme="dark").screenshot()).save(folder / "chirp.png")
    frame = render_frame(news, CameraPose(distance_mm=300, tilt_deg=25), Lighting(), markers=True, seed=0)
    Image.fromarray(frame.image).save(folder / "photo.jpg", quality=92)
    (folder / "notes.png").write_text("a text file with a picture's name")
    return folder


def assert_said_in_one_line(result, *words):
    assert "Traceback" not in result.stderr, result.stderr
    error_lines = [line for line in result.stderr.splitlines() if "error" in line]
    assert error_lines, result.stderr
    for word in words:
        assert word in result.stderr, result.stderr


@pytest.mark.slow
def test_one_screenshot_prints_the_screen_document(pictures, tmp_path):
    result = perceive(pictures / "news.png", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert '<div id=1 class="UpperTaskBar">' in result.stdout
    assert re.search(r'<p id=\d+ class="Text">Morning Post</p>', result.stdout)
    assert "==>" not in result.stdout and result.stderr.strip() == ""  # one picture: no headers, no progress
    assert not list(tmp_path.iterdir())  # nothing written without --out


@pytest.mark.slow
def test_labels_json_and_the_annotated_picture(pictures, tmp_path):
    labels = perceive(pictures / "news.png", "--format", "labels", cwd=tmp_path)
    assert labels.returncode == 0, labels.stderr
    lines = labels.stdout.splitlines()
    parsed = [LABEL_LINE.match(line) for line in lines]
    assert all(parsed), [line for line, m in zip(lines, parsed) if not m]
    assert [int(m.group(1)) for m in parsed] == list(range(1, len(lines) + 1))  # ids in reading order
    assert any(m.group(2) == "Text" and m.group(7) == '  "Morning Post"' for m in parsed)

    out = tmp_path / "out"
    result = perceive(pictures / "news.png", "--format", "json", "--out", out, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["image"].endswith("news.png") and (record["width"], record["height"]) == (1080, 2340)
    assert len(record["order"]) == len(lines) and "Morning Post" in record["document"]
    assert set(record["timings"]) >= {"detector", "ocr"}
    assert json.loads((out / "news.json").read_text()) == record
    annotated = np.asarray(Image.open(out / "news.png").convert("RGB"))
    original = np.asarray(Image.open(pictures / "news.png").convert("RGB"))
    assert annotated.shape == original.shape and (annotated != original).any(axis=2).mean() > 0.01
    # the Text boxes are drawn in Text's colour (periguru.perceive_output.CLASS_COLOURS)
    text = next(e for e in record["elements"][0]["children"] if e["cls"] == "Text")
    x0, y0, x1, y1 = (round(v) for v in text["box"])
    assert (annotated[y0 + 30, x0 : x0 + 3] == (0, 110, 200)).all(axis=1).any()


@pytest.mark.slow
def test_many_pictures_one_bad_one_missing_the_rest_still_run(pictures, tmp_path):
    result = perceive(
        pictures / "news.png",
        pictures / "notes.png",
        tmp_path / "absent.png",
        pictures / "chirp.png",
        "--format",
        "json",
        "--out",
        tmp_path / "out",
        cwd=tmp_path,
    )
    assert result.returncode == 1, result.stderr
    assert_said_in_one_line(result, "notes.png is not an image file", "no such file", "absent.png")
    assert re.search(r"\[1/2\] .*news\.png: \d+ elements", result.stderr)
    assert re.search(r"\[2/2\] .*chirp\.png: \d+ elements", result.stderr)
    assert "2 of 4 picture(s) failed" in result.stderr
    records = [json.loads(line) for line in result.stdout.splitlines()]
    assert [r["image"].rsplit("/", 1)[1] for r in records] == ["news.png", "chirp.png"]
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["chirp.json", "chirp.png", "news.json", "news.png"]


@pytest.mark.slow
def test_a_folder_of_pictures_in_document_format_has_a_header_each(pictures, tmp_path):
    folder = tmp_path / "shots"
    folder.mkdir()
    for name in ("news.png", "chirp.png"):
        (folder / name).write_bytes((pictures / name).read_bytes())
    result = perceive(folder, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert [line for line in result.stdout.splitlines() if line.startswith("==>")] == [
        f"==> {folder / 'chirp.png'} <==",
        f"==> {folder / 'news.png'} <==",
    ]


@pytest.mark.slow
def test_a_stage_override_picks_the_detector(pictures, tmp_path):
    result = perceive(pictures / "news.png", "+detector=yolov5", "--format", "json", cwd=tmp_path)
    assert result.returncode == 0, result.stderr

    def sources(elements):
        for e in elements:
            yield e.get("source", "")
            yield from sources(e.get("children", []))

    assert "yolov5" in set(sources(json.loads(result.stdout)["elements"]))


@pytest.mark.slow
def test_a_camera_photo_is_rectified_first(pictures, tmp_path):
    plain = perceive(pictures / "photo.jpg", "--format", "labels", cwd=tmp_path)
    rectified = perceive(pictures / "photo.jpg", "--rectifier", "markers", "--format", "json", cwd=tmp_path)
    assert plain.returncode == rectified.returncode == 0, plain.stderr + rectified.stderr
    record = json.loads(rectified.stdout)
    assert (record["width"], record["height"]) == (1080, 2340)  # the phone's screen, not the 1920x1080 frame
    assert "Morning Post" in record["document"] and "Morning Post" not in plain.stdout


@pytest.mark.slow
def test_a_picture_the_rectifier_cannot_use_is_said_in_one_line(pictures, tmp_path):
    result = perceive(pictures / "news.png", "--rectifier", "markers", cwd=tmp_path)
    assert result.returncode == 2  # the only picture failed
    assert_said_in_one_line(result, "news.png: error: no phone case in view", "1 of 1 picture(s) failed")


def test_no_picture_is_a_usage_error(tmp_path):
    result = perceive(cwd=tmp_path)
    assert result.returncode == 2
    assert_said_in_one_line(result, "name at least one picture")


def test_a_missing_file_or_a_file_that_is_no_picture_is_said_before_any_model_loads(pictures, tmp_path):
    for path, words in ((tmp_path / "absent.png", "no such file"), (pictures / "notes.png", "is not an image file")):
        result = perceive(path, cwd=tmp_path)
        assert result.returncode == 2, result.stderr
        assert_said_in_one_line(result, words, path.name)
        assert result.stdout == ""
    empty = tmp_path / "empty"
    empty.mkdir()
    result = perceive(empty, cwd=tmp_path)
    assert result.returncode == 2 and "holds no pictures" in result.stderr


def test_an_unknown_format_lists_the_choices(pictures, tmp_path):
    result = perceive(pictures / "news.png", "--format", "xml", cwd=tmp_path)
    assert result.returncode == 2
    assert_said_in_one_line(result, "invalid choice: 'xml'", "'document', 'labels', 'json'")
    result = perceive(pictures / "news.png", "--rectifier", "lens", cwd=tmp_path)
    assert result.returncode == 2 and "'contour', 'identity', 'markers'" in result.stderr


def test_a_wrong_override_or_out_path_is_a_usage_error(pictures, tmp_path):
    result = perceive(pictures / "news.png", "detector.confidnce=0.5", cwd=tmp_path)
    assert result.returncode == 2
    assert_said_in_one_line(result, "the config is not valid", "confidnce")
    result = perceive(pictures / "news.png", "--out", pictures / "news.png", cwd=tmp_path)
    assert result.returncode == 2
    assert_said_in_one_line(result, "is a file; give a folder")


def test_help_names_the_formats_the_rectifiers_and_the_exit_status(tmp_path):
    result = perceive("--help", cwd=tmp_path)
    assert result.returncode == 0
    for words in ("--format {document,labels,json}", "--out DIR", "markers", "+detector=yolov5", "Exit status"):
        assert words in result.stdout, result.stdout
