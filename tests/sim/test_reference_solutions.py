"""Every task's predicate is false at the start and true after its reference solution, replayed as
pixel touches through the `direct` actuator — at the default look and under other themes and sizes."""

import pytest

from periguru.sim.tasks import file_tasks
from periguru.sim.tasks.replay import replay
from periguru.sim.tasks.suites import load_suite

FILE_TASKS = file_tasks()
LOOKS = [
    ("dark-large", (1080, 2340)),
    ("grape-dark-compact", (720, 1600)),
    ("sand", (720, 1600)),
    ("slate-dark-compact", (1080, 2340)),
]


def test_there_are_tasks_in_both_suites():
    assert load_suite("single") and load_suite("multi")
    assert all(t.optimal_steps == 1 for t in load_suite("single"))
    assert all(t.optimal_steps >= 2 for t in load_suite("multi"))


@pytest.mark.parametrize("task", FILE_TASKS, ids=lambda t: t.id)
def test_reference_solution_solves_the_task(task):
    phone = task.new_phone()
    assert not task.is_solved(phone), "the task is already solved at the start"
    assert replay(task, phone), f"after the reference solution the state is {phone.state}"


@pytest.mark.slow
@pytest.mark.parametrize("index", range(len(LOOKS)))
def test_reference_solutions_hold_under_other_looks(index):
    theme, size = LOOKS[index]
    for task in FILE_TASKS[index :: len(LOOKS)]:
        phone = task.new_phone(theme=theme, size=size, seed=index + 1)
        assert not task.is_solved(phone), task.id
        assert replay(task, phone), f"{task.id} under {theme} {size}"


def test_reference_steps_name_ground_truth_nodes():
    from periguru.sim.tasks import get_task
    from periguru.sim.tasks.replay import perform

    task = get_task("news.search_mars")
    phone = task.new_phone()
    kinds = []
    for step in task.reference_steps(phone):
        kinds.append(step.kind)
        if step.kind in ("tap", "long_press"):
            assert step.node is not None and step.node.bounds.area > 0
        assert perform(phone, step).ok
    assert kinds == ["tap", "tap", "text", "tap"]
    assert task.is_solved(phone)
