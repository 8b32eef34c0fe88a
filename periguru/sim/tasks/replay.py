"""Reference solutions: resolve each step against the phone's ground truth when it is reached, and
execute it as pixel touches through the `direct` actuator."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from ...actions import Action, Back, LongPress, Scroll, Tap, Text
from ...episode import Outcome
from ..errors import TaskError
from ..runtime.ground_truth import element_of, ground_truth_screen
from ..runtime.node import Node
from .loader import Step, Task
from .selectors import describe, select


@dataclass
class ResolvedStep:
    """A reference step at the moment it is due: its kind and the ground-truth node it addresses."""

    number: int  # 1-based
    kind: str  # tap | long_press | text | scroll | back
    node: Node | None  # the addressed node (tap, long_press; scroll with `in`)
    text: str = ""
    direction: str = ""
    step: Step | None = None
    until: dict | None = None  # scroll: stop once this selector matches a fully visible node

    def describe(self) -> str:
        what = self.node.describe() if self.node is not None else ""
        extra = repr(self.text) if self.kind == "text" else self.direction
        return " ".join(part for part in (self.kind, extra, what) if part)


def resolve(task: Task, step: Step, phone, number: int) -> ResolvedStep:
    node = None
    if step.selector is not None:
        node = select(phone.hierarchy(), step.selector)
        if node is None:
            raise TaskError(
                f"task {task.id}, reference step {number} ({step.kind} {describe(step.selector)}, "
                f"{step.file}:{step.line}): nothing on screen {phone.screen_name!r} matches"
            )
    return ResolvedStep(number, step.kind, node, step.text, step.direction, step, step.until)


MAX_EXTRA_SCROLLS = 5


def reached(phone, selector: dict | None) -> bool:
    """Whether a scroll step's `until` selector matches a fully visible node now."""
    if selector is None:
        return False
    node = select(phone.hierarchy(), selector)
    return node is not None and node.fully_visible


def reference_steps(task: Task, phone) -> Iterator[ResolvedStep]:
    """Each step resolved when asked for: perform one before asking for the next."""
    for number, step in enumerate(task.solution, 1):
        yield resolve(task, step, phone, number)


def action_of(resolved: ResolvedStep, element_id: int | None) -> Action:
    if resolved.kind == "tap":
        return Tap(element_id)
    if resolved.kind == "long_press":
        return LongPress(element_id)
    if resolved.kind == "text":
        return Text(resolved.text)
    if resolved.kind == "scroll":
        return Scroll(resolved.direction, element_id)
    return Back()


def default_actuator(phone):
    from ...session import Session
    from ..plugins.direct import DirectActuator

    return DirectActuator(Session(run_dir=Path("."), phone=phone))


def perform(phone, resolved: ResolvedStep, actuator=None) -> Outcome:
    """Execute a resolved step through an actuator (default: `direct`) on the ground-truth screen."""
    actuator = actuator or default_actuator(phone)
    if resolved.kind == "scroll" and resolved.until is not None:
        # Scroll distances differ between sizes and densities: scroll until the target is in view.
        if reached(phone, resolved.until):
            return Outcome(True, "already in view", changed=False)
        for _ in range(1 + MAX_EXTRA_SCROLLS):
            outcome = _perform_once(phone, resolved, actuator)
            if not outcome.ok or reached(phone, resolved.until):
                return outcome
        return Outcome(
            False,
            f"scrolled {1 + MAX_EXTRA_SCROLLS} times and {describe(resolved.until)} is still not in view",
            reason="cannot_scroll",
        )
    return _perform_once(phone, resolved, actuator)


def _perform_once(phone, resolved: ResolvedStep, actuator) -> Outcome:
    screen, by_id = ground_truth_screen(phone)
    element_id = None
    if resolved.node is not None:
        # A scroll resolved earlier may refer to a node of an older layout: find it again.
        try:
            element_id = element_of(by_id, resolved.node)
        except KeyError:
            again = select(phone.hierarchy(), resolved.step.selector) if resolved.step else None
            if again is None:
                return Outcome(
                    False, "the addressed element is gone from the screen", changed=False, reason="no_element"
                )
            screen, by_id = ground_truth_screen(phone)
            element_id = element_of(by_id, again)
    return actuator.perform(action_of(resolved, element_id), screen)


def scroll_into_view(task: Task, step: Step, phone, number: int, actuator) -> ResolvedStep:
    """Resolve a tap or long press, scrolling the screen (down, then up) while its node is off screen.

    Solutions scroll explicitly at the default size and density; at others a node may sit just below
    the fold, and this keeps the reference replayable under every look."""
    try:
        return resolve(task, step, phone, number)
    except TaskError as missing:
        if step.kind not in ("tap", "long_press"):
            raise
        for direction, times in (("down", 6), ("up", 12)):
            for _ in range(times):
                outcome = actuator.perform(Scroll(direction), ground_truth_screen(phone)[0])
                try:
                    return resolve(task, step, phone, number)
                except TaskError:
                    pass
                if outcome.reason == "cannot_scroll":  # the swipe moved nothing: this way is exhausted
                    break
        raise missing


def replay(task: Task, phone, actuator=None) -> bool:
    """Play the whole reference solution; True when the task is solved at the end."""
    actuator = actuator or default_actuator(phone)
    for number, step in enumerate(task.solution, 1):
        resolved = scroll_into_view(task, step, phone, number, actuator)
        outcome = perform(phone, resolved, actuator)
        if not outcome.ok:
            raise TaskError(
                f"task {task.id}, reference step {resolved.number} ({resolved.describe()}) failed: {outcome.feedback}"
            )
    return task.is_solved(phone)
