"""The task maker: for each task, a fresh procedural screen, a theme, and one thing to do on it.

Task kinds are dealt round-robin so that the suite covers icons, ordinals, text entry, scrolling,
long presses, pop-ups, tabs, drawers and toggles evenly. A candidate is kept only when its reference
solution, replayed as touches on its own theme, solves it (and its predicate is false at the start);
scrolls are added in front of a step whose target starts below the fold.
"""

from __future__ import annotations

import random

from ...errors import PeriguruError
from ..render.themes import theme_names
from ..spec.loader import build_app
from ..tasks.loader import Task, build_task
from .builder import Candidate
from .screens import generate_screen

KINDS = (
    "icon",
    "ordinal",
    "toggle",
    "text",
    "named",
    "tabs",
    "long_press",
    "trailing",
    "popup",
    "scroll",
    "drawer",
    "bottom_nav",
    "fab",
    "button",
    "chips",
    "drawer_item",
)
MAX_SCREENS_PER_TASK = 60
MAX_REVEAL_SCROLLS = 6


def _resolved_scroll(number: int):
    from ..tasks.replay import ResolvedStep

    return ResolvedStep(number, "scroll", None, direction="down")


def _reveal_scrolls(task: Task, selector: dict) -> int | None:
    """How many swipes down bring the selector's node fully into view, or None."""
    from ..tasks.replay import perform, reached

    phone = task.new_phone()
    for scrolls in range(MAX_REVEAL_SCROLLS + 1):
        if reached(phone, selector):
            return scrolls
        perform(phone, _resolved_scroll(scrolls + 1))
    return None


def _solves(task: Task) -> bool:
    from ..tasks.replay import replay

    phone = task.new_phone()
    if task.is_solved(phone):
        return False
    try:
        return replay(task, phone)
    except PeriguruError:
        return False


def _task(app, candidate: Candidate, index: int, theme: str, steps: list) -> Task:
    """A task on a generated one-screen app, shown in its own theme unless a caller picks another."""
    raw = {
        "id": f"{app.id}.{candidate.kind}",
        "instruction": candidate.instruction,
        "kind": "single" if len(steps) == 1 else "multi",
        "suite": "generated",
        "tags": sorted(set(candidate.tags) | {"generated"}),
        "theme": theme,
        "success": candidate.success,
        "solution": steps,
    }
    task = build_task(raw, app, f"<generated task {index}>", 0)
    task.spec = app
    return task


def make_task(index: int, seed: int = 0) -> Task:
    """Task number `index` of the generated suite for `seed` (the same numbers give the same task)."""
    rng = random.Random(f"periguru-generated:{seed}:{index}")
    kind = KINDS[index % len(KINDS)]
    themes = theme_names()
    for _attempt in range(MAX_SCREENS_PER_TASK):
        app_id = f"gen{index:03d}"
        theme = rng.choice(themes)
        raw_app, candidates = generate_screen(rng, app_id, dark="dark" in theme.split("-"))
        options = [c for c in candidates if c.kind == kind]
        if not options:
            continue
        app = build_app(raw_app, f"<generated app {app_id}>")
        for candidate in rng.sample(options, len(options)):
            steps = list(candidate.solution)
            if candidate.reveal is not None:
                probe = _task(app, candidate, index, theme, steps)
                scrolls = _reveal_scrolls(probe, candidate.reveal)
                if scrolls is None:
                    continue
                if scrolls == 0:
                    continue
                # the last swipe names its target, so that other sizes and densities scroll on to it
                steps = (
                    [{"scroll": "down"}] * (scrolls - 1)
                    + [{"scroll": {"direction": "down", "until": candidate.reveal}}]
                    + steps
                )
            task = _task(app, candidate, index, theme, steps)
            if _solves(task):
                return task
    raise PeriguruError(f"could not generate task {index} ({kind}) in {MAX_SCREENS_PER_TASK} screens")


def make_tasks(count: int = 64, seed: int = 0) -> list[Task]:
    return [make_task(i, seed) for i in range(count)]
