"""The paper's measures over task results: success rate per split and steps of successful multi tasks."""

from __future__ import annotations

import statistics
from collections import defaultdict

from .results import TaskResult

SPLITS = ("multi", "single", "generated")


def success_rate(results: list[TaskResult]) -> float | None:
    return sum(r.success for r in results) / len(results) if results else None


def aggregate(results: list[TaskResult]) -> dict:
    by_split = defaultdict(list)
    for result in results:
        by_split[result.suite if result.suite in SPLITS else result.kind].append(result)
    summary = {"tasks": len(results)}
    for split in SPLITS:
        summary[f"sr_{split}"] = success_rate(by_split.get(split, []))
        summary[f"n_{split}"] = len(by_split.get(split, []))
    solved_multi = [r.steps for r in by_split.get("multi", []) if r.success]
    summary["avg_steps_multi"] = statistics.mean(solved_multi) if solved_multi else None
    stage_values = defaultdict(list)
    for result in results:
        for stage, ms in result.stage_ms.items():
            stage_values[stage].append(ms)
    summary["stage_ms_p50"] = {k: statistics.median(v) for k, v in sorted(stage_values.items())}
    steps = sum(r.steps for r in results)
    summary["prompt_tokens_per_step"] = (sum(r.prompt_tokens for r in results) / steps) if steps else 0
    summary["cost"] = sum(r.cost for r in results)
    summary["wall_s"] = sum(r.wall_s for r in results)
    summary["errors"] = sum(r.result == "error" for r in results)
    return summary


ROUTE_PREFIX = {"plan": "plan", "execution": "exec"}


def route_summary(results: list[TaskResult], routes: list[str]) -> dict:
    """The first route's measures as `aggregate` gives them, then Plan SR and Execution SR side by
    side (`plan_sr_multi`, `exec_sr_multi`, ...; None for a route that was not run), and the tasks
    planned right whose execution failed."""
    by_route = {route: [r for r in results if r.route == route] for route in routes}
    summary = aggregate(by_route[routes[0]])
    summary["routes"] = list(routes)
    for route, prefix in ROUTE_PREFIX.items():
        measured = aggregate(by_route[route]) if route in by_route else {}
        for split in SPLITS:
            summary[f"{prefix}_sr_{split}"] = measured.get(f"sr_{split}")
        summary[f"{prefix}_avg_steps_multi"] = measured.get("avg_steps_multi")
    if "plan" in by_route and "execution" in by_route:
        planned = {r.task_id for r in by_route["plan"] if r.success}
        summary["lost_in_execution"] = sorted(
            r.task_id for r in by_route["execution"] if not r.success and r.task_id in planned
        )
    return summary
