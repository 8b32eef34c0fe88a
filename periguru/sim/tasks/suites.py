"""Task suites by name. "single" and "multi" (and any `suite:` named in a task file) come from the
task files; other suites are registered in code, e.g. the procedurally generated one:

    from periguru.sim.tasks.suites import register_suite
    register_suite("generated", build_generated_tasks)   # a function returning list[Task]

A suite module named in SUITE_MODULES is imported the first time its suite is asked for.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable

from ..errors import TaskError

SUITE_MODULES = {"generated": "periguru.sim.generated"}
_registered: dict[str, Callable] = {}
_cache: dict[str, list] = {}


def register_suite(name: str, loader: Callable[[], list]) -> None:
    _registered[name] = loader
    _cache.pop(name, None)


def _import_for(name: str) -> None:
    module = SUITE_MODULES.get(name)
    if module and name not in _registered:
        try:
            importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name and module.startswith(exc.name):
                return
            raise


def suite_names() -> list[str]:
    from .loader import file_tasks

    return sorted({t.suite for t in file_tasks()} | set(_registered) | set(SUITE_MODULES))


def load_suite(name: str) -> list:
    from .loader import file_tasks

    _import_for(name)
    if name in _registered:
        if name not in _cache:
            _cache[name] = list(_registered[name]())
        return list(_cache[name])
    tasks = [t for t in file_tasks() if t.suite == name]
    if not tasks and name not in ("single", "multi"):
        raise TaskError(f"unknown suite {name!r}; suites: {', '.join(suite_names())}")
    return tasks


def find_in_suites(task_id: str):
    for name in list(SUITE_MODULES) + list(_registered):
        try:
            tasks = load_suite(name)
        except TaskError:
            continue
        for task in tasks:
            if task.id == task_id:
                return task
    return None
