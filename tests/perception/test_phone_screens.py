"""Perception against the simulated phone's ground truth, on a few screens and themes."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from periguru.evaluation.scoring import score_screen, summary, truths_from_nodes

phone_module = pytest.importorskip("periguru.sim.runtime.phone")
ROOT = Path(__file__).resolve().parents[2]
# tuning themes only: the benchmark's held-out themes stay unseen
SCREENS = [
    ("messages", "home", "ocean"),
    ("headlines", "home", "dark"),
    ("bazaar", "home", "light"),
    ("campus", "explore", "ocean-dark"),
]


def shown(app, screen, theme):
    return phone_module.Phone(app, theme=theme, size=(1080, 2340), seed=0, start=screen)


@pytest.fixture(scope="module")
def scores(perception):
    out = []
    for app, name, theme in SCREENS:
        phone = shown(app, name, theme)
        screen = perception.perceive(phone.screenshot())
        truths, items = truths_from_nodes(phone.hierarchy(), phone.size)
        out.append(score_screen(screen, truths, items))
    return out


@pytest.mark.slow
def test_elements_lists_texts_and_order_match_the_ground_truth(scores):
    result = summary(scores)
    assert result["element_f1_50"] >= 0.85
    assert result["ocr_char_accuracy"] >= 0.97
    assert result["list_recall"] >= 0.8
    assert result["list_precision"] >= 0.5
    assert result["order_kendall_tau"] >= 0.9


@pytest.mark.slow
def test_a_focused_field_opens_a_keyboard_perception_sees(perception):
    phone = shown("messages", "contacts", "dark")
    field = next(n for n in phone.nodes() if n.vins == "EditText")
    phone.tap(field.bounds.center.x, field.bounds.center.y)
    assert phone.keyboard_visible
    screen = perception.perceive(phone.screenshot())
    assert screen.keyboard is not None and screen.keyboard.box.iou(phone.layout().keyboard) > 0.8
    keys = {k.label for k in phone.keyboard_keys() if len(k.label) == 1}
    assert not keys & {e.text for e in screen.walk()}


@pytest.mark.slow
def test_the_document_of_a_phone_screen_reads_like_the_papers(perception):
    from periguru.formatters.document import render_document

    phone = shown("messages", "home", "light")
    document = render_document(perception.perceive(phone.screenshot()))
    assert '<div id=1 class="UpperTaskBar">' in document
    assert document.count('class="ListItem"') >= 5
    names = [n.text for n in phone.nodes() if n.vins == "Text" and n.text][:4]
    assert sum(name in document for name in names) >= 3


@pytest.mark.slow
def test_the_benchmark_prints_its_figures_as_one_json_line():
    done = subprocess.run(
        [
            sys.executable,
            str(ROOT / "benchmarks" / "perception.py"),
            "--json",
            "--apps",
            "messages",
            "--limit",
            "2",
            "--no-keyboard",
        ],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["screens"] == 2
    for key in (
        "element_precision_50",
        "element_recall_50",
        "element_f1_50",
        "element_f1_75",
        "ocr_char_accuracy",
        "list_recall",
        "list_precision",
        "order_kendall_tau",
        "latency_ms_p50",
        "latency_ms_p95",
        "stage_ms_p50",
    ):
        assert key in result
    assert 0 < result["element_f1_50"] <= 1 and result["stage_ms_p50"]["ocr"] > 0


@pytest.mark.slow
def test_the_detector_benchmark_scores_both_detectors_at_three_ious():
    done = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "detector.py"), "--json", "--limit", "2", "--detectors", "uied"],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["screens"] == 2 and set(result["uied"]) == {"0.5", "0.75", "0.95", "latency_ms_p50"}
    assert 0 < result["uied"]["0.5"]["f1"] <= 1 and result["paper_yolov5"]["0.5"] == [0.788, 0.863, 0.824]
