"""The generated suite: single-screen tasks on procedurally generated screens (the analogue of the
paper's 64 RICO tasks), each with its own layout, content and theme, all from a seed.

    from periguru.sim.tasks import load_suite
    tasks = load_suite("generated")          # 64 tasks, seed 0
    phone = tasks[0].new_phone()             # in the task's own theme

`make_tasks(count, seed)` builds other sizes and seeds.
"""

from __future__ import annotations

from ..tasks.loader import Task
from ..tasks.suites import register_suite
from .maker import make_task, make_tasks

SUITE_SIZE = 64
SUITE_SEED = 0


def generated_suite() -> list[Task]:
    return make_tasks(SUITE_SIZE, SUITE_SEED)


register_suite("generated", generated_suite)

__all__ = ["generated_suite", "make_task", "make_tasks", "SUITE_SIZE", "SUITE_SEED"]
