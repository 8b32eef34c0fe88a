"""Tasks: an instruction, a success predicate over the phone's state, and a reference solution.

    task = get_task("news.open_top_story")
    phone = task.new_phone(theme="dark")
    task.is_solved(phone)            # False at the start
    replay(task, phone)              # the reference solution as pixel touches (periguru.sim.tasks.replay)

Suites: `load_suite("single" | "multi" | "generated" | ...)`; see periguru.sim.tasks.suites.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from ...errors import PeriguruError
from ..errors import SpecError, TaskError
from ..render.themes import parse_theme
from ..spec.expressions import Expr, compile_expr
from ..spec.loader import compile_value
from ..spec.model import AppSpec, Effect
from ..spec.search_path import SearchPath
from ..spec.yaml_loader import SpecList, load_yaml, parse_yaml
from .selectors import check_selector

BUILTIN_DIR = Path(__file__).parents[1] / "data" / "tasks"
TASKS_PATH_VARIABLE = "PERIGURU_TASKS_PATH"
_search = SearchPath(BUILTIN_DIR, TASKS_PATH_VARIABLE)
KINDS = ("single", "multi")
TAGS = (
    "list",
    "icon",
    "ordinal",
    "text",
    "scroll",
    "long_press",
    "back",
    "popup",
    "tabs",
    "drawer",
    "switch",
    "checkbox",
    "grid",
    "carousel",
    "navigation",
    "search",
    "toolbar",
    "generated",
)
TASK_KEYS = (
    "id",
    "instruction",
    "kind",
    "suite",
    "optimal_steps",
    "tags",
    "start",
    "state",
    "set",
    "theme",
    "success",
    "solution",
    "description",
)
STEP_KINDS = ("tap", "long_press", "text", "scroll", "back")
DIRECTIONS = ("up", "down", "left", "right")


@dataclass
class Step:
    """One reference step: tap / long_press (a selector), text (what to type), scroll, back."""

    kind: str
    selector: dict | None = None
    text: str = ""
    direction: str = ""
    until: dict | None = None
    file: str = ""
    line: int = 0


@dataclass
class Task:
    id: str
    app: str
    instruction: str
    kind: str
    optimal_steps: int
    success: Expr
    solution: list[Step]
    tags: list[str] = field(default_factory=list)
    start: str | list[str] | None = None  # the start screen, or the back stack (bottom first)
    state: dict = field(default_factory=dict)
    set: dict = field(default_factory=dict)  # state variables computed at the start: name -> Expr / Template
    theme: str | None = None  # the look new_phone() uses unless the caller picks one
    suite: str = ""
    file: str = ""
    line: int = 0
    spec: AppSpec | None = None  # for tasks on generated apps that have no app file

    def app_spec(self) -> AppSpec:
        if self.spec is not None:
            return self.spec
        from ..spec.apps import get_app

        return get_app(self.app)

    def new_phone(self, theme: str | None = None, size=(1080, 2340), seed: int = 0):
        """A phone at the task's start: its screen (or back stack), state and `set` values, in `theme`
        (default: the task's own theme, else light)."""
        from ..runtime.phone import Phone

        phone = Phone(
            self.app_spec(),
            theme=theme or self.theme or "light",
            size=size,
            seed=seed,
            state=self.state,
            start=self.start,
        )
        if self.set:
            phone.run([Effect("set", self.set, self.file, self.line)])
        return phone

    def is_solved(self, phone) -> bool:
        return bool(self.success.evaluate(phone._state.namespace()))

    def reference_steps(self, phone) -> Iterator:
        """The reference solution, each step resolved against the phone *when it is reached*:
        perform a step (e.g. `periguru.sim.tasks.replay.perform`) before asking for the next."""
        from .replay import reference_steps

        return reference_steps(self, phone)

    def to_dict(self) -> dict:
        data = {
            "id": self.id,
            "app": self.app,
            "instruction": self.instruction,
            "kind": self.kind,
            "optimal_steps": self.optimal_steps,
            "tags": list(self.tags),
            "suite": self.suite,
            "success": self.success.source,
        }
        if self.theme:
            data["theme"] = self.theme
        return data


def add_task_dir(path) -> None:
    """Also load the task files of this folder."""
    _search.add(path)
    _loaded.cache_clear()


def task_dirs() -> list[Path]:
    return _search.folders()


def _fail(message: str, file: str, line: int):
    raise SpecError(message, file, line)


def _step(raw, file: str, line: int) -> Step:
    if raw == "back":
        return Step("back", file=file, line=line)
    if isinstance(raw, str):
        _fail(f"unknown step {raw!r}: steps are tap, long_press, text, scroll or back", file, line)
    if not isinstance(raw, dict) or len(raw) != 1:
        _fail("a step is `back` or a one-key mapping: tap, long_press, text or scroll", file, line)
    ((kind, arg),) = raw.items()
    if kind in ("tap", "long_press"):
        return Step(kind, check_selector(arg, file, line), file=file, line=line)
    if kind == "text":
        if not isinstance(arg, (str, int, float)) or isinstance(arg, bool) or str(arg) == "":
            _fail("text takes the words to type", file, line)
        return Step("text", text=str(arg), file=file, line=line)
    if kind == "scroll":
        if isinstance(arg, str):
            arg = {"direction": arg}
        if (
            not isinstance(arg, dict)
            or arg.get("direction") not in DIRECTIONS
            or set(arg) - {"direction", "in", "until"}
        ):
            _fail(
                "scroll takes a direction (up, down, left, right) or {direction, in: selector, until: selector}",
                file,
                line,
            )
        selector = check_selector(arg["in"], file, line) if "in" in arg else None
        until = check_selector(arg["until"], file, line) if "until" in arg else None
        return Step("scroll", selector, direction=arg["direction"], until=until, file=file, line=line)
    if kind == "back":
        return Step("back", file=file, line=line)
    _fail(f"unknown step {kind!r}: steps are {', '.join(STEP_KINDS)}", file, line)


def build_task(raw, app: AppSpec, file: str, line: int) -> Task:
    if not isinstance(raw, dict):
        _fail("a task is a mapping with id, instruction, kind, success and solution", file, line)
    line = getattr(raw, "line", line)
    lines = getattr(raw, "key_lines", {})
    at = lambda key: lines.get(key, line)
    unknown = [k for k in raw if k not in TASK_KEYS]
    if unknown:
        _fail(f"unknown task key {unknown[0]!r}; keys: {', '.join(TASK_KEYS)}", file, at(unknown[0]))
    for key in ("id", "instruction", "kind", "success", "solution"):
        if key not in raw:
            _fail(f"the task needs {key!r}", file, line)
    task_id = raw["id"]
    if not isinstance(task_id, str) or not task_id.startswith(f"{app.id}.") or len(task_id) <= len(app.id) + 1:
        _fail(f"a task id is <app>.<name>, e.g. {app.id}.open_first, not {task_id!r}", file, at("id"))
    if not isinstance(raw["instruction"], str) or not raw["instruction"].strip():
        _fail("the instruction must be a non-empty text", file, at("instruction"))
    if raw["kind"] not in KINDS:
        _fail(f"kind is single or multi, not {raw['kind']!r}", file, at("kind"))
    known = frozenset(app.data) | frozenset(app.state)
    success = compile_expr(raw["success"], file, at("success"), known)
    solution_raw = raw["solution"]
    if not isinstance(solution_raw, list) or not solution_raw:
        _fail("the solution is a non-empty list of steps", file, at("solution"))
    steps = [
        _step(s, file, solution_raw.line_of(i) if isinstance(solution_raw, SpecList) else at("solution"))
        for i, s in enumerate(solution_raw)
    ]
    optimal = raw.get("optimal_steps", len(steps))
    if not isinstance(optimal, int) or isinstance(optimal, bool) or optimal != len(steps):
        _fail(f"optimal_steps is {optimal!r} but the solution has {len(steps)} steps", file, at("optimal_steps"))
    if raw["kind"] == "single" and len(steps) != 1:
        _fail(f"a single-step task has one step, this one has {len(steps)} (make it kind: multi)", file, at("kind"))
    if raw["kind"] == "multi" and len(steps) < 2:
        _fail("a multi-step task has at least two steps (make it kind: single)", file, at("kind"))
    tags = raw.get("tags", [])
    if not isinstance(tags, list) or any(t not in TAGS for t in tags):
        bad = next((t for t in tags if t not in TAGS), tags) if isinstance(tags, list) else tags
        _fail(f"unknown tag {bad!r}; tags: {', '.join(TAGS)}", file, at("tags"))
    start = _start(raw.get("start"), app, file, at("start"))
    state = raw.get("state") or {}
    if not isinstance(state, dict):
        _fail("state is a mapping of state variables to initial values", file, at("state"))
    for name in state:
        if name not in app.state:
            _fail(f"{name!r} is not a state variable of app {app.id!r}", file, at("state"))
    computed = _set(raw.get("set"), app, known, file, at("set"))
    theme = raw.get("theme")
    if theme is not None:
        try:
            parse_theme(theme if isinstance(theme, str) else repr(theme), app.color)
        except PeriguruError as exc:
            _fail(str(exc), file, at("theme"))
    suite = raw.get("suite", raw["kind"])
    return Task(
        id=task_id,
        app=app.id,
        instruction=raw["instruction"].strip(),
        kind=raw["kind"],
        optimal_steps=optimal,
        success=success,
        solution=steps,
        tags=list(tags),
        start=start,
        state=dict(state),
        set=computed,
        theme=theme,
        suite=str(suite),
        file=file,
        line=line,
    )


def _start(start, app: AppSpec, file: str, line: int):
    """A start screen, or the back stack as a list of screen names, bottom first."""
    if start is None:
        return None
    screens = [start] if isinstance(start, str) else start
    if not isinstance(screens, list) or not screens:
        _fail("start is a screen name or a list of screen names (the back stack, bottom first)", file, line)
    for screen in screens:
        if not isinstance(screen, str) or screen not in app.screens:
            _fail(f"app {app.id!r} has no screen {screen!r}; screens: {', '.join(app.screens)}", file, line)
    return start if isinstance(start, str) else list(screens)


def _set(raw, app: AppSpec, known: frozenset, file: str, line: int) -> dict:
    """`set`: state variables computed at the start, with values like the `set` effect's."""
    if raw is None:
        return {}
    if not isinstance(raw, dict) or not raw:
        _fail(
            "set is a mapping of state variables to expressions, e.g. {current: \"find(articles, 'a2')\"}", file, line
        )
    lines = getattr(raw, "key_lines", {})
    out = {}
    for name, value in raw.items():
        if name not in app.state:
            _fail(f"{name!r} is not a state variable of app {app.id!r}", file, lines.get(name, line))
        out[name] = compile_value(value, file, lines.get(name, line), known)
    return out


def build_task_file(raw, file: str, app: AppSpec | None = None) -> list[Task]:
    if not isinstance(raw, dict) or set(raw) - {"app", "tasks"} or "app" not in raw or "tasks" not in raw:
        _fail("a task file is a mapping with app and tasks", file, getattr(raw, "line", 1))
    if app is None:
        from ..spec.apps import get_app

        try:
            app = get_app(raw["app"])
        except SpecError:
            raise
        except PeriguruError as exc:
            _fail(str(exc), file, raw.line_of("app") if hasattr(raw, "line_of") else 1)
    tasks_raw = raw["tasks"]
    if not isinstance(tasks_raw, list):
        _fail("tasks is a list of tasks", file, raw.line_of("tasks"))
    tasks = [build_task(t, app, file, tasks_raw.line_of(i)) for i, t in enumerate(tasks_raw)]
    seen: dict[str, Task] = {}
    for task in tasks:
        if task.id in seen:
            _fail(f"duplicate task id {task.id!r} (also at line {seen[task.id].line})", file, task.line)
        seen[task.id] = task
    return tasks


def load_task_file(path, app: AppSpec | None = None) -> list[Task]:
    return build_task_file(load_yaml(path), str(path), app)


def load_task_text(text: str, file: str = "<tasks>", app: AppSpec | None = None) -> list[Task]:
    return build_task_file(parse_yaml(text, file), file, app)


def task_files() -> list[Path]:
    files = []
    for folder in task_dirs():
        if folder.is_dir():
            files.extend(sorted(folder.glob("*.yaml")))
    return files


@lru_cache(maxsize=1)
def _loaded() -> tuple[tuple[Task, ...], tuple[SpecError, ...]]:
    """Every task file's tasks, and the error of each file that could not be loaded: one broken
    file (or the broken app it names) is reported and skipped, the other files' tasks still load."""
    tasks, where, broken = [], {}, []
    for path in task_files():
        try:
            file_tasks_ = load_task_file(path)
            for task in file_tasks_:
                if task.id in where:
                    raise SpecError(f"duplicate task id {task.id!r} (also in {where[task.id]})", task.file, task.line)
        except SpecError as error:
            broken.append(error)
            logging.getLogger(__name__).warning("skipped a task file: %s", error)
            continue
        except PeriguruError as error:
            broken.append(SpecError(str(error), str(path)))
            logging.getLogger(__name__).warning("skipped a task file: %s: %s", path, error)
            continue
        where.update((task.id, task.file) for task in file_tasks_)
        tasks.extend(file_tasks_)
    return tuple(tasks), tuple(broken)


def _all_file_tasks() -> tuple[Task, ...]:
    return _loaded()[0]


def broken_task_files() -> list[SpecError]:
    """The errors of the task files that were skipped (each names its file and line)."""
    return list(_loaded()[1])


def file_tasks() -> list[Task]:
    """Every task of every task file."""
    return list(_all_file_tasks())


def get_task(task_id: str) -> Task:
    for task in _all_file_tasks():
        if task.id == task_id:
            return task
    from .suites import find_in_suites

    task = find_in_suites(task_id)
    if task is not None:
        return task
    apps = sorted({t.app for t in _all_file_tasks()})
    examples = ", ".join(t.id for t in _all_file_tasks()[:4])
    skipped = "".join(f"; skipped, broken: {error}" for error in broken_task_files())
    raise TaskError(
        f"unknown task {task_id!r}. Task ids look like <app>.<name> (apps with tasks: "
        f"{', '.join(apps) or 'none'}; e.g. {examples}){skipped}"
    )


def load_suite(name: str) -> list[Task]:
    from .suites import load_suite as _load

    return _load(name)
