"""benchmarks/perception.py --screens real, end to end in a subprocess: the same keys as on the
simulated screens plus max_prediction_ratio, on a folder made here from a simulated phone's
screenshot and on two of the committed real screens."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from PIL import Image

from periguru.evaluation.real_screens import Element, Label
from periguru.evaluation.scoring import truths_from_nodes

REPO = Path(__file__).resolve().parents[2]
ROOT = REPO / "data" / "real_screens"
SIM_KEYS = {"element_f1_50", "element_f1_75", "ocr_char_accuracy", "order_kendall_tau", "latency_ms_p50", "screens"}

pytestmark = pytest.mark.slow


def bench(*args: str) -> tuple[dict, str]:
    run = subprocess.run(
        [sys.executable, str(REPO / "benchmarks" / "perception.py"), "--screens", "real", "--json", *args],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    return json.loads(run.stdout.strip().splitlines()[-1]), run.stderr


def simulated_set(folder: Path) -> None:
    """A one-screen set in the real screens' format, from the simulated phone and its ground truth."""
    from periguru.sim.runtime.phone import Phone

    phone = Phone("chirp", theme="light", size=(540, 1170), seed=0)
    (folder / "images").mkdir(parents=True)
    (folder / "labels").mkdir()
    Image.fromarray(phone.screenshot()).save(folder / "images" / "chirp.png")
    truths, _ = truths_from_nodes(phone.hierarchy(), (540, 1170))
    elements = [
        Element(t.cls, [round(t.box.x0), round(t.box.y0), round(t.box.x1), round(t.box.y1)], t.text) for t in truths
    ]
    label = Label("images/chirp.png", [540, 1170], "android", "light", elements, "the simulator", True)
    (folder / "labels" / "chirp.json").write_text(label.to_json())


def test_the_benchmark_scores_a_folder_of_labelled_screens_with_the_simulated_sets_figures(tmp_path):
    simulated_set(tmp_path / "set")
    result, log = bench("--real-root", str(tmp_path / "set"), "--verbose")
    assert result.keys() >= SIM_KEYS and result["screen_set"] == "real" and result["screens"] == 1
    assert result["element_f1_50"] > 0.6  # the simulator's own screen, read with its own truth
    assert result["max_prediction_screen"] == "chirp" and 0.5 < result["max_prediction_ratio"] < 2
    assert result["list_recall"] is None  # real labels carry no list items
    assert log.startswith("chirp: ") and " matched, " in log


@pytest.mark.skipif(
    not (ROOT / "images" / "amber-key.png").exists() or not (ROOT / "images" / "braincup-menu.png").exists(),
    reason="the real screens' pictures are not on this machine",
)
def test_the_benchmark_on_two_real_screens_says_which_screen_reported_the_most():
    result, log = bench("--ids", "amber-key", "braincup-menu", "--verbose")
    assert result["screens"] == 2 and result.keys() >= SIM_KEYS
    assert result["max_prediction_screen"] in ("amber-key", "braincup-menu")
    assert result["elements"] == 8 + 23
    assert "amber-key: " in log and "braincup-menu: " in log


def test_a_missing_folder_is_one_json_error_line(tmp_path):
    run = subprocess.run(
        [sys.executable, str(REPO / "benchmarks" / "perception.py"), "--screens", "real", "--real-root", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 1
    assert "no label files" in json.loads(run.stdout.strip().splitlines()[-1])["error"]
