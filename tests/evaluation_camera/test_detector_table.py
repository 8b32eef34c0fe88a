"""benchmarks/detector.py as the paper's Table II: the scores it counts, the table it prints with the
paper's rows beside, its JSON, and a --models list it refuses saying what is wrong."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from periguru.evaluation.detection_table import PAPER_TABLE_II, DetectionCounts, paper_row, table
from periguru.evaluation.scoring import Truth
from periguru.geometry import Box
from periguru.perception.yolo import WEIGHTS

ROOT = Path(__file__).resolve().parents[2]
BENCHMARK = ROOT / "benchmarks" / "detector.py"


def run_benchmark(*arguments, cwd=ROOT):
    env = {**os.environ, "MUJOCO_GL": "egl"}
    return subprocess.run(
        [sys.executable, str(BENCHMARK), *arguments], capture_output=True, text=True, timeout=600, cwd=cwd, env=env
    )


def test_a_box_counts_at_each_iou_it_reaches_and_with_the_class_only_when_it_is_right():
    counts = DetectionCounts()
    truths = [Truth("Text", Box(0, 0, 100, 20)), Truth("Icon", Box(200, 0, 240, 40))]
    counts.add(truths, [("Text", Box(0, 0, 100, 22)), ("Image", Box(200, 0, 240, 40)), ("Text", Box(500, 0, 520, 9))])
    agnostic, with_class = counts.scores(), counts.scores(with_class=True)
    assert agnostic["0.5"] == {"precision": 0.667, "recall": 1.0, "f1": 0.8}
    assert agnostic["0.95"]["recall"] == 0.5  # 100x20 in 100x22 is IoU 0.91: only the icon is that tight
    assert with_class["0.5"]["recall"] == 0.5 and with_class["0.95"]["recall"] == 0.0


def test_the_paper_row_is_found_by_the_variant_name_however_it_is_written():
    assert [paper_row(n) for n in ("shape + colour", "shape+color", "none", "Baseline", "yolov5")] == [
        "shape+colour",
        "shape+colour",
        "baseline",
        "baseline",
        None,
    ]


def test_the_table_puts_the_papers_row_under_the_measured_one_and_lists_the_rest():
    scores = DetectionCounts().scores()
    assert "paper" not in table({"shape": scores}, "title", paper=False)
    printed = table({"shape": scores, "yolov5": scores}, "title").splitlines()
    shape = next(k for k, line in enumerate(printed) if line.startswith("shape "))
    assert printed[shape + 1].split() == [
        "paper",
        "0.769",
        "/",
        "0.876",
        "/",
        "0.819",
        "0.749",
        "/",
        "0.876",
        "/",
        "0.808",
        "0.534",
        "/",
        "0.715",
        "/",
        "0.611",
    ]
    rest = [line.split()[0] for line in printed[printed.index(next(x for x in printed if "Table II" in x)) + 1 :]]
    assert rest == ["baseline", "colour", "shape"]  # baseline, colour aug., shape + colour


@pytest.mark.parametrize(
    "models, what",
    [
        (["shape"], "--models takes NAME=PATH.onnx"),
        (["shape=/no/such/model.onnx"], "no model file at /no/such/model.onnx"),
        (["shape=README.md"], "README.md is not an ONNX file"),
        ([f"a={WEIGHTS}", f"a={WEIGHTS}"], "names the row 'a' twice"),
        ([f"with_class={WEIGHTS}"], "'with_class' is a key of the result"),
    ],
)
def test_a_model_list_it_cannot_use_is_refused_saying_what_is_wrong(models, what):
    done = run_benchmark("--models", *models)
    assert done.returncode == 2 and what in done.stderr, done.stderr[-1000:]


def test_a_file_that_is_no_model_is_refused_with_the_loaders_reason(tmp_path):
    fake = tmp_path / "shape.onnx"
    fake.write_text("not a network")
    done = run_benchmark("--models", f"shape={fake}")
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert done.returncode == 1 and "cannot load the model" in result["error"] and str(fake) in result["error"]


def test_a_rig_setting_it_does_not_know_is_refused_with_the_known_ones():
    done = run_benchmark("--screens", "camera", "--rig-setting", "sideways/dim")
    assert done.returncode == 2 and "a pose of default, steeper, oblique" in done.stderr, done.stderr[-1000:]


@pytest.mark.slow
def test_the_json_gives_each_models_row_at_three_ious_with_and_without_the_class():
    done = run_benchmark("--screens", "sim", "--limit", "1", "--models", f"shape+colour={WEIGHTS}", f"other={WEIGHTS}")
    assert done.returncode == 0, done.stderr[-2000:]
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["rows"] == ["shape+colour", "other"] and result["screens"] == 1 and result["truths"] > 10
    for row in result["rows"]:
        assert set(result[row]) == {"0.5", "0.75", "0.95", "latency_ms_p50"}
        assert set(result["with_class"][row]) == {"0.5", "0.75", "0.95"}
        assert set(result[row]["0.5"]) == {"precision", "recall", "f1"} and 0 < result[row]["0.5"]["f1"] <= 1
        assert result["with_class"][row]["0.5"]["f1"] <= result[row]["0.5"]["f1"]
    scores = {row: {t: result[row][t] for t in ("0.5", "0.75", "0.95")} for row in result["rows"]}
    assert scores["shape+colour"] == scores["other"]  # the same model scores the same
    assert result["paper_table_ii"]["shape+colour"]["0.95"] == list(PAPER_TABLE_II["shape+colour"]["0.95"])
    assert "Table II" in result["paper_source"]
    assert "shape+colour" in done.stdout and "  paper  " in done.stdout


@pytest.mark.slow
def test_the_camera_screens_are_rendered_once_into_the_cache_and_scored(tmp_path):
    pytest.importorskip("periguru_mujoco")
    cache = tmp_path / "camera"
    arguments = ("--screens", "camera", "--limit", "1", "--camera", "960", "540", "--cache", str(cache), "--json")
    first = run_benchmark(*arguments)
    assert first.returncode == 0, first.stderr[-2000:]
    result = json.loads(first.stdout.strip().splitlines()[-1])
    assert result["screen_set"] == "camera" and result["rows"] == ["yolov5"] and result["screens"] == 1
    assert result["camera"] == {"width": 960, "height": 540, "cache": str(cache), "refused": 0}
    assert 0 < result["yolov5"]["0.5"]["f1"] <= 1 and (cache / "000.png").exists()
    stamp = (cache / "000.png").stat().st_mtime_ns
    again = run_benchmark(*arguments, "--screenshots")
    read_back = json.loads(again.stdout.strip().splitlines()[-1])
    assert set(read_back["screenshot"]) == {"yolov5"} and 0 < read_back["screenshot"]["yolov5"]["0.5"]["f1"] <= 1
    assert read_back["with_class"] == result["with_class"] and read_back["yolov5"]["0.95"] == result["yolov5"]["0.95"]
    assert (cache / "000.png").stat().st_mtime_ns == stamp  # read back, not rendered again
