"""periguru-bench for real: a few tasks, resumed, swept, reported."""

import csv
import json
import os
import subprocess
import sys

import pytest
from bench_helpers import bench, lines


@pytest.mark.slow
def test_a_run_records_every_task_and_a_rerun_resumes(tmp_path):
    run_dir = tmp_path / "run"
    args = (
        f"hydra.run.dir={run_dir}",
        "bench.suites=[single]",
        "bench.limit=3",
        "llm.name=oracle",
        "bench.progress=false",
    )
    first = bench(*args, cwd=tmp_path)
    assert first.returncode == 0, first.stderr[-3000:]
    results = lines(run_dir / "results.jsonl")
    assert len(results) == 3 and all(r["suite"] == "single" for r in results)
    summary = json.loads((run_dir / "summary.json").read_text())
    assert summary["tasks"] == 3 and summary["sr_single"] == sum(r["success"] for r in results) / 3
    assert (run_dir / "index.html").exists() and (run_dir / "results.md").exists()
    for r in results:
        assert (tmp_path / r["episode_dir"] / "report.html").exists() or (
            run_dir / "episodes" / r["task_id"] / "report.html"
        ).exists()
    assert json.loads(first.stdout.strip().splitlines()[-1])["tasks"] == 3

    again = bench(*args, cwd=tmp_path)
    assert again.returncode == 0, again.stderr[-3000:]
    assert "3 tasks already done" in again.stdout
    assert len(lines(run_dir / "results.jsonl")) == 3


@pytest.mark.slow
def test_a_sweep_makes_one_table_row_per_configuration(tmp_path):
    sweep = tmp_path / "sweep"
    result = bench(
        "-m",
        f"hydra.sweep.dir={sweep}",
        "bench.suites=[single]",
        "bench.limit=2",
        "llm.name=oracle",
        "bench.progress=false",
        "formatter.name=document,labels",
        cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    rows = list(csv.DictReader((sweep / "results.csv").open()))
    assert sorted(r["prompt"] for r in rows) == ["document", "labels"]
    assert all(r["exec_sr_multi"] == "" for r in rows)
    assert "not run" in (sweep / "results.md").read_text()
    assert (sweep / "success_rate.png").stat().st_size > 5000
    assert (sweep / "index.html").exists()


@pytest.mark.slow
def test_a_remote_model_without_its_key_stops_at_once(tmp_path):
    pytest.importorskip("periguru_litellm")
    env = {k: v for k, v in os.environ.items() if k != "OPENAI_API_KEY"}
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "periguru.bench.cli",
            f"hydra.run.dir={tmp_path / 'r'}",
            "+llm=gpt-4o",
            "bench.progress=false",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
    )
    assert result.returncode == 2 and "OPENAI_API_KEY" in result.stderr and "Traceback" not in result.stderr
