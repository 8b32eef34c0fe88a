"""Plan SR and Execution SR from one periguru-bench run: the routes, their results, their table."""

import csv
import json
import subprocess
import sys

import pytest
from bench_helpers import bench, lines
from hydra import compose, initialize_config_module

from periguru.bench.metrics import route_summary
from periguru.bench.results import TaskResult
from periguru.bench.routes import route_config, routes_of, uses_rig
from periguru.errors import PeriguruError


def composed(*overrides):
    with initialize_config_module("periguru.conf", version_base=None):
        return compose("bench", overrides=list(overrides))


@pytest.mark.slow
def test_without_a_rig_only_plan_sr_runs_and_with_one_both_do():
    assert routes_of(composed()) == ["plan"] and not uses_rig(composed())
    assert routes_of(composed("camera.name=mujoco")) == ["execution", "plan"]
    assert routes_of(composed("+rig.name=anything")) == ["execution", "plan"]
    assert routes_of(composed("bench.routes=[execution]")) == ["execution"]
    with pytest.raises(PeriguruError, match="bench.routes"):
        routes_of(composed("bench.routes=[plan,sideways]"))


def test_the_plan_route_swaps_the_rig_for_the_software_stages_and_keeps_the_decision():
    cfg = composed(
        "camera.name=mujoco",
        "rectifier.name=markers",
        "actuator.name=mujoco",
        "+rig.camera.width=640",
        "+rig.name=mujoco",
        "formatter.name=labels",
        "llm.name=oracle",
        "agent.feedback=false",
    )
    plan = route_config(cfg, "plan")
    assert dict(plan.camera) == {"name": "screenshot"} and dict(plan.rectifier) == {"name": "identity"}
    assert plan.actuator.name == "direct" and plan.actuator.snap_to_interactive is True
    assert plan.rig is None
    assert plan.formatter.name == "labels" and plan.llm.name == "oracle" and plan.agent.feedback is False
    assert plan.detector == cfg.detector and plan.bench == cfg.bench
    assert route_config(cfg, "execution") is cfg
    software = composed("+actuator.snap_to_interactive=false")
    assert route_config(software, "plan") is software  # no rig: the configured stages run as given


def result(task_id, route, success, suite="multi", steps=4):
    return TaskResult(task_id, suite, suite, "app", success, steps, 3, "finished", route=route)


def test_summary_holds_plan_and_execution_rates_and_what_the_rig_lost():
    results = [
        result("a", "execution", True),
        result("a", "plan", True),
        result("b", "execution", False),
        result("b", "plan", True, steps=3),
        result("c", "execution", True, "single", 2),
        result("c", "plan", False, "single", 2),
    ]
    summary = route_summary(results, ["execution", "plan"])
    assert summary["exec_sr_multi"] == 0.5 and summary["plan_sr_multi"] == 1.0
    assert summary["exec_sr_single"] == 1.0 and summary["plan_sr_single"] == 0.0
    assert summary["sr_multi"] == 0.5 and summary["tasks"] == 3  # the first route, as before routes
    assert summary["avg_steps_multi"] == 4 and summary["plan_avg_steps_multi"] == 3.5
    assert summary["lost_in_execution"] == ["b"]
    plan_only = route_summary([r for r in results if r.route == "plan"], ["plan"])
    assert plan_only["exec_sr_multi"] is None and "lost_in_execution" not in plan_only


@pytest.mark.slow
def test_one_run_records_both_routes_per_task_resumes_and_fills_both_columns(tmp_path):
    run_dir = tmp_path / "run"
    args = (
        f"hydra.run.dir={run_dir}",
        "bench.suites=[single]",
        "bench.limit=2",
        "llm.name=oracle",
        "bench.progress=false",
        "bench.routes=[execution,plan]",
    )
    first = bench(*args, cwd=tmp_path)
    assert first.returncode == 0, first.stderr[-3000:]
    results = lines(run_dir / "results.jsonl")
    assert sorted((r["task_id"], r["route"]) for r in results) == sorted(
        (t, route) for t in {r["task_id"] for r in results} for route in ("execution", "plan")
    )
    assert {r["episode_dir"].split("/")[-2] for r in results} == {"episodes", "plan_episodes"}
    summary = json.loads((run_dir / "summary.json").read_text())
    assert summary["routes"] == ["execution", "plan"] and summary["config"]["mode"] == "execution"
    solved = {route: sum(r["success"] for r in results if r["route"] == route) / 2 for route in ("execution", "plan")}
    assert summary["exec_sr_single"] == solved["execution"] and summary["plan_sr_single"] == solved["plan"]
    row = next(csv.DictReader((run_dir / "results.csv").open()))
    assert float(row["exec_sr_single"]) == solved["execution"] and float(row["plan_sr_single"]) == solved["plan"]
    assert "Execution SR multi" in (run_dir / "index.html").read_text()

    # a crash between the routes of a task: only the missing route runs again
    kept = [
        line
        for line in (run_dir / "results.jsonl").read_text().splitlines()
        if not (json.loads(line)["route"] == "plan" and json.loads(line)["task_id"] == results[-1]["task_id"])
    ]
    (run_dir / "results.jsonl").write_text("\n".join(kept) + "\n")
    again = bench(*args, cwd=tmp_path)
    assert again.returncode == 0, again.stderr[-3000:]
    assert "3 tasks already done" in again.stdout and "1 to go" in again.stdout
    assert len(lines(run_dir / "results.jsonl")) == 4


@pytest.mark.slow
def test_a_rig_run_gives_execution_sr_through_the_arm_and_plan_sr_in_software(tmp_path, calibrated_rig_env):
    env = calibrated_rig_env
    run_dir = tmp_path / "run"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "periguru.bench.cli",
            f"hydra.run.dir={run_dir}",
            "+rig=mujoco",
            "bench.suites=[single]",
            "bench.limit=2",
            "llm.name=oracle",
            "bench.progress=false",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=1800,
        env=env,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    results = lines(run_dir / "results.jsonl")
    assert sorted(r["route"] for r in results) == ["execution"] * 2 + ["plan"] * 2
    summary = json.loads((run_dir / "summary.json").read_text())
    assert summary["config"]["rig"] and summary["config"]["actuator"] == "mujoco"
    assert summary["exec_sr_single"] is not None and summary["plan_sr_single"] == 1.0
    executed = [r for r in results if r["route"] == "execution"]
    assert all(r["stage_ms"].get("camera", 0) > 0 and r["stage_ms"].get("rectifier", 0) > 0 for r in executed)
    assert all(list((run_dir / "episodes" / r["task_id"]).glob("step_*_camera.jpg")) for r in executed)
    assert not list((run_dir / "plan_episodes").glob("*/step_*_camera.jpg"))  # the plan route saw screenshots
    row = next(csv.DictReader((run_dir / "results.csv").open()))
    assert row["exec_sr_single"] != "" and row["plan_sr_single"] != ""
