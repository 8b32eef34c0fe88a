"""benchmarks/icons.py as a user runs it: a small sample, the last line one JSON object with the
figures the issue asks for."""

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
@pytest.mark.skipif(importlib.util.find_spec("qtawesome") is None, reason="the held-out family needs the [train] extra")
def test_the_icon_benchmark_prints_its_figures_as_one_json_line():
    command = [sys.executable, str(ROOT / "benchmarks" / "icons.py"), "--json", "--per-glyph", "1", "--screens", "3"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    result = json.loads(done.stdout.strip().splitlines()[-1])
    for key in ("trained_top1", "trained_labelled_rate", "held_out_wrong_rate", "held_out_right_rate"):
        assert 0.0 <= result[key] <= 1.0, key
    assert result["held_out_family"] == "fontawesome5"
    assert result["counts"]["crops"] == 1154 and result["counts"]["with_a_right_label"] > 150
    assert result["held_out_wrong_rate"] <= 0.05 and result["trained_top1"] >= 0.9
