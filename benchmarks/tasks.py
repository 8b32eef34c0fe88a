"""The apps and task suites: how many, how long, whether every reference solution works, how fast
a screen renders.

    python benchmarks/tasks.py --json

reference_solved: the fraction of tasks (single, multi, extra and generated) whose predicate is false at
the start and true after the reference solution, replayed as pixel touches through the `direct`
actuator. render_ms_p50: the median time to lay out and paint one 1080x2340 screen (every screen of
every app, in rotating themes, after one warm-up pass). The last line of stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

SIZE = (1080, 2340)


def replay_ok(task) -> tuple[bool, str]:
    from periguru.errors import PeriguruError
    from periguru.sim.tasks.replay import replay

    phone = task.new_phone(size=SIZE)
    if task.is_solved(phone):
        return False, "the predicate is already true at the start"
    try:
        return (True, "") if replay(task, phone) else (False, "the predicate is false after the solution")
    except PeriguruError as exc:
        return False, str(exc)


def render_times(repeats: int) -> list[float]:
    from periguru.errors import PeriguruError
    from periguru.sim.render.themes import theme_names
    from periguru.sim.runtime.phone import Phone
    from periguru.sim.spec.apps import app_ids, get_app

    themes = theme_names()
    phones = []
    for app in app_ids():
        for screen in get_app(app).screens:
            phone = Phone(app, theme=themes[len(phones) % len(themes)], size=SIZE, start=screen)
            try:
                phone.render()
            except PeriguruError as exc:  # a screen that only makes sense with state set on the way
                print(f"render skipped {app}/{screen}: {exc}", file=sys.stderr)
                continue
            phones.append(phone)
    times = []
    for round_ in range(repeats + 1):
        for phone in phones:
            start = time.perf_counter()
            phone.render()
            if round_:  # the first round warms the glyph and picture caches
                times.append((time.perf_counter() - start) * 1000)
    return times


def measure(repeats: int) -> dict:
    from periguru.sim.spec.apps import app_ids, get_app
    from periguru.sim.tasks import load_suite

    apps = [get_app(a) for a in app_ids()]
    suites = {name: load_suite(name) for name in ("single", "multi", "extra", "generated")}
    failures = []
    solved = total = 0
    for tasks in suites.values():
        for task in tasks:
            ok, why = replay_ok(task)
            total += 1
            solved += ok
            if not ok:
                failures.append(f"{task.id}: {why}")
    multi = suites["multi"]
    times = render_times(repeats)
    return {
        "apps": len(apps),
        "domains": len({a.domain for a in apps}),
        "single": len(suites["single"]),
        "multi": len(multi),
        "generated": len(suites["generated"]),
        "multi_mean_optimal": round(statistics.mean(t.optimal_steps for t in multi), 3) if multi else 0.0,
        "reference_solved": round(solved / total, 4) if total else 0.0,
        "render_ms_p50": round(statistics.median(times), 1) if times else 0.0,
    }, failures


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the figures as one JSON object, last")
    parser.add_argument("--repeats", type=int, default=2, help="render passes over every screen (default 2)")
    args = parser.parse_args(argv)
    result, failures = measure(max(1, args.repeats))
    for failure in failures:
        print(f"not solved: {failure}", file=sys.stderr)
    for key, value in result.items():
        print(f"{key:>20}: {value}")
    if args.json:
        print(json.dumps(result))
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
