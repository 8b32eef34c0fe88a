"""Backend `oracle`, for evaluation only: it reads the task's reference solution and the simulated
phone's ground truth, which no real backend can, and answers with the *perceived* element that
best covers the ground-truth target. Its score is the ceiling that perception and execution
allow any LLM that chooses ids (or grid cells) on the same prompts."""

from __future__ import annotations

from .. import hookimpl
from ..actions import GRID_AREAS, Action, Back, Cell, Finish, LongPress, Scroll, Tap, Text, format_action
from ..elements import Element
from ..errors import PeriguruError
from ..geometry import Box
from ..screen import Screen
from ..stages import Prompt, Reply
from ..targets import GridTargets

NOTICE = "Oracle (evaluation only: it reads the task's reference solution and the phone's ground truth)."


def best_element(screen: Screen, target: Box) -> tuple[Element | None, str]:
    """The perceived element whose centre lies in the target and overlaps it most; else the one
    overlapping most; else the one whose centre is nearest. Returns it and how it was chosen."""
    elements = [e for e in screen.walk() if e.cls != "Keyboard" and e.box.area > 0]
    if not elements:
        return None, "nothing was perceived on the screen"
    inside = [e for e in elements if target.contains(e.box.center)]
    if inside:
        return max(inside, key=lambda e: (target.iou(e.box), -e.box.area)), "its centre lies on the target"
    overlapping = [e for e in elements if target.intersection(e.box) > 0]
    if overlapping:
        return max(overlapping, key=lambda e: target.iou(e.box)), "it overlaps the target, off-centre"
    centre = target.center
    nearest = min(elements, key=lambda e: e.box.distance_to(centre))
    return nearest, "no perceived element overlaps the target; it is the nearest"


def best_cell(target: Box, grid: GridTargets) -> Cell:
    """The grid cell and sub-area whose point lies nearest the target's centre."""
    centre = target.center
    best, best_distance = Cell(1), float("inf")
    for index in range(1, grid.cells + 1):
        for area in GRID_AREAS:
            point = grid.point_of(Cell(index, area))
            distance = (point.x - centre.x) ** 2 + (point.y - centre.y) ** 2
            if target.contains(point):
                distance -= 1e12
            if distance < best_distance:
                best, best_distance = Cell(index, area), distance
    return best


class OracleLlm:
    def __init__(self, session=None):
        task = getattr(session, "task", None)
        phone = getattr(session, "phone", None)
        if task is None or phone is None or not getattr(task, "solution", None):
            raise PeriguruError(
                "the oracle (evaluation only) needs a simulated task with a reference solution: "
                "run it with task.id=ID (periguru-bench does), not a free instruction"
            )
        self.task, self.phone = task, phone

    def decide(self, prompt: Prompt) -> Reply:
        done = sum(
            1 for s in prompt.history if s.outcome.ok and s.action is not None and not isinstance(s.action, Finish)
        )
        action, why = self._next(prompt, done)
        return Reply(text=f"{NOTICE}\nThought: {why}\nFunction: {format_action(action)}", backend="oracle")

    def _next(self, prompt: Prompt, done: int) -> tuple[Action, str]:
        from ..sim.tasks.replay import resolve

        if done >= len(self.task.solution):
            return Finish(), f"all {len(self.task.solution)} reference steps are done"
        try:
            step = resolve(self.task, self.task.solution[done], self.phone, done + 1)
        except PeriguruError as error:
            return (
                Finish(),
                f"reference step {done + 1} cannot be followed here ({error}); an earlier action went astray",
            )
        where = f"reference step {done + 1} of {len(self.task.solution)}: {step.describe()}"
        if step.kind == "text":
            return Text(step.text), where
        if step.kind == "back":
            return Back(), where
        if step.kind == "scroll":
            in_list = None
            if step.node is not None:
                element, _ = best_element(prompt.screen, step.node.bounds)
                in_list = element.id if element is not None and element.cls == "List" else None
            return Scroll(step.direction, in_list), where
        target: int | Cell
        if isinstance(prompt.targets, GridTargets):
            cell = best_cell(step.node.bounds, prompt.targets)
            target = cell
            chosen = f"grid cell {cell.index} ({cell.area}) is nearest the target"
        else:
            element, chosen = best_element(prompt.screen, step.node.bounds)
            if element is None:
                return Finish(), f"{where}; {chosen}"
            target = element.id
            chosen = f"element {element.id} ({element.cls} {element.content!r}): {chosen}"
        action = Tap(target) if step.kind == "tap" else LongPress(target)
        return action, f"{where}; {chosen}"


@hookimpl
def register_llms(register):
    register("oracle", OracleLlm)
