"""Tasks: an instruction, a success predicate over the phone's state and a reference solution;
suites of them by name, and the replay of reference solutions (docs/app-spec.md, "Tasks").

    from periguru.sim.tasks import get_task, load_suite
"""

from .loader import (
    Step,
    Task,
    add_task_dir,
    file_tasks,
    get_task,
    load_suite,
    load_task_file,
    load_task_text,
    task_dirs,
)

__all__ = [
    "Step",
    "Task",
    "add_task_dir",
    "file_tasks",
    "get_task",
    "load_suite",
    "load_task_file",
    "load_task_text",
    "task_dirs",
]
