"""Runs every task of the chosen suites under one configuration, once per route (Execution SR through
a rig, Plan SR in software: periguru.bench.routes); resumes where it stopped."""

from __future__ import annotations

import statistics
import sys
import time
import traceback
from collections import defaultdict
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from ..episode import Episode
from ..errors import PeriguruError
from ..guard.guard import count_decisions
from ..runner import run_task
from .metrics import route_summary
from .results import TaskResult, append_result, load_results
from .routes import episodes_folder, route_config, routes_of, uses_rig


def select_tasks(cfg: DictConfig) -> list:
    from ..sim.tasks import load_suite

    bench = cfg.bench
    tasks = []
    for suite in bench.suites:
        chosen = load_suite(str(suite))
        if bench.get("apps"):
            chosen = [t for t in chosen if t.app in set(bench.apps)]
        if bench.get("limit"):
            chosen = chosen[: int(bench.limit)]
        tasks.extend((str(suite), task) for task in chosen)
    if not tasks:
        raise PeriguruError(f"no tasks in suites {list(bench.suites)}; the suites are single, multi, generated")
    return tasks


def stage_means(episode: Episode) -> dict[str, float]:
    values = defaultdict(list)
    for step in episode.steps:
        for stage, ms in step.timings.items():
            values[stage].append(ms)
    return {stage: statistics.mean(v) for stage, v in values.items()}


def result_of(suite: str, task, episode: Episode, wall_s: float, folder: Path, route: str = "plan") -> TaskResult:
    return TaskResult(
        route=route,
        task_id=task.id,
        suite=suite,
        kind=task.kind,
        app=task.app,
        success=bool(episode.success),
        steps=len(episode.steps),
        optimal_steps=int(task.optimal_steps),
        result=episode.result,
        reason=episode.reason,
        wall_s=wall_s,
        stage_ms=stage_means(episode),
        prompt_tokens=sum(s.usage.prompt_tokens for s in episode.steps),
        completion_tokens=sum(s.usage.completion_tokens for s in episode.steps),
        cost=sum(s.usage.cost for s in episode.steps),
        episode_dir=str(folder),
    )


def ensure_calibrated(cfg: DictConfig, routes: list[str]) -> None:
    """Before the rig's first touch: a simulated rig names `rig.ensure_calibrated` ("module:function",
    called with the config: reuses a valid calibration file, else makes one); with `bench.calibrate:
    false`, or a rig without one, the actuator's own check stands (a missing or stale calibration
    stops the run with how to make one)."""
    rig = cfg.get("rig") or {}
    target = rig.get("ensure_calibrated")
    if "execution" not in routes or not target or not cfg.bench.get("calibrate", True):
        return
    import importlib

    module, _, function = str(target).partition(":")
    try:
        ensure = getattr(importlib.import_module(module), function)
    except (ImportError, AttributeError) as error:
        raise PeriguruError(
            f"rig.ensure_calibrated = {target} cannot be loaded ({error}); is the rig's plugin installed?"
        ) from None
    ensure(cfg)


def run_benchmark(cfg: DictConfig, out_dir: Path, progress: bool = True) -> dict:
    from tqdm import tqdm

    from .html_report import write_episode_report, write_index

    out_dir.mkdir(parents=True, exist_ok=True)
    tasks = select_tasks(cfg)
    routes = routes_of(cfg)
    configs = {route: route_config(cfg, route) for route in routes}
    runs = [(suite, task, route) for suite, task in tasks for route in routes]
    finished = {(r.task_id, r.route) for r in load_results(out_dir)}
    pending = [(suite, task, route) for suite, task, route in runs if (task.id, route) not in finished]
    if pending:
        ensure_calibrated(cfg, [route for _, _, route in pending])
    if finished:
        print(f"bench: {len(finished)} tasks already done in {out_dir}, {len(pending)} to go", flush=True)
    started = time.perf_counter()
    bar = tqdm(
        total=len(runs),
        initial=len(runs) - len(pending),
        desc=str(cfg.bench.name),
        unit="task",
        disable=not progress,
        file=sys.stderr,
        dynamic_ncols=True,
    )
    successes = dict.fromkeys(routes, 0)
    for suite, task, route in pending:
        folder = out_dir / episodes_folder(routes, route) / task.id
        task_cfg = OmegaConf.merge(configs[route], {"task": {"id": task.id, "instruction": None}})
        begun = time.perf_counter()
        try:
            episode = run_task(task_cfg, folder, quiet=True)
        except PeriguruError:
            bar.close()
            raise
        except Exception as error:  # a broken task must not lose the others
            episode = Episode(
                task=task.instruction,
                task_id=task.id,
                app=task.app,
                result="error",
                reason=f"{type(error).__name__}: {error}",
                success=False,
            )
            (folder / "error.txt").parent.mkdir(parents=True, exist_ok=True)
            (folder / "error.txt").write_text(traceback.format_exc())
        result = result_of(suite, task, episode, time.perf_counter() - begun, folder, route)
        append_result(out_dir, result)
        write_episode_report(folder)
        successes[route] += result.success
        bar.update(1)
        bar.set_postfix({f"{route} ok": n for route, n in successes.items()})
    bar.close()
    results = load_results(out_dir)
    summary = route_summary(results, routes)
    summary["config"] = describe_config(cfg, routes)
    summary["wall_s_this_run"] = time.perf_counter() - started
    summary["guard_would_ask"] = count_decisions(out_dir)  # actions the guard would have asked the user about
    import json

    (out_dir / "summary.json").write_text(json.dumps(summary, indent=1))
    write_index(out_dir, results, summary)
    return summary


def describe_config(cfg: DictConfig, routes: list[str] | None = None) -> dict:
    llm = cfg.llm
    return {
        "formatter": str(cfg.formatter.name),
        "llm": str(llm.name),
        "model": str(llm.get("model", llm.name)),
        "image": bool(cfg.agent.use_image),
        "detector": str(cfg.detector.name),
        "clusterer": str(cfg.clusterer.name),
        "sorter": str(cfg.sorter.name),
        "retriever": str(cfg.retriever.name),
        "icon_labeller": str(cfg.icon_labeller.name),
        "feedback": bool(cfg.agent.feedback),
        "mode": "execution" if "execution" in (routes or routes_of(cfg)) else "plan",
        "rig": bool(uses_rig(cfg)),
        "camera": str(cfg.camera.name),
        "rectifier": str(cfg.rectifier.name),
        "actuator": str(cfg.actuator.name),
    }
