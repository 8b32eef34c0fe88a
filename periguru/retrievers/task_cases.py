"""Solved tasks of the simulated phone's suites as cases: each reference solution is played on a
fresh phone and written down in the step language, by what each touched node says."""

from __future__ import annotations

from functools import lru_cache

from ..errors import PeriguruError
from .case_db import Case
from .case_steps import CaseStep

SUITES = ("single", "multi")


def _label(node) -> str:
    """What a person would call the node: its text, its description, its hint, or its first text."""
    for candidate in node.walk():
        for value in (candidate.text, candidate.content_desc, candidate.hint):
            if value and value.strip():
                return " ".join(value.split())
    return ""


def _steps(task) -> tuple[str, ...]:
    from ..sim.tasks.replay import perform, reference_steps

    phone = task.new_phone()
    steps = []
    for resolved in reference_steps(task, phone):
        if resolved.kind in ("tap", "long_press"):
            verb = "Tap" if resolved.kind == "tap" else "Long_press"
            steps.append(str(CaseStep(verb, _label(resolved.node).replace('"', "'"))))
        elif resolved.kind == "text":
            steps.append(str(CaseStep("Type", resolved.text.replace('"', "'"))))
        elif resolved.kind == "scroll":
            steps.append(str(CaseStep("Scroll", resolved.direction)))
        else:
            steps.append("Back")
        perform(phone, resolved)
    return (*steps, "Finish")


@lru_cache(maxsize=1)
def _cases(suites: tuple[str, ...]) -> tuple[Case, ...]:
    from ..sim.tasks import load_suite

    cases = []
    for suite in suites:
        for task in load_suite(suite):
            try:
                cases.append(Case(task.instruction, task.app, _steps(task), task.id))
            except PeriguruError:  # a reference solution that does not replay is not a solved case
                continue
    return tuple(cases)


def cases_from_task_suites(suites: tuple[str, ...] = SUITES) -> list[Case]:
    try:
        import periguru.sim.tasks  # noqa: F401
    except ImportError:
        return []
    return list(_cases(tuple(suites)))
