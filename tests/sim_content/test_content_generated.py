"""The generated suite: at least 64 single-screen tasks on procedural screens, varied and seeded,
each solved by its reference solution in its own theme."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

from periguru.sim.generated import make_tasks
from periguru.sim.generated.maker import KINDS
from periguru.sim.tasks import get_task, load_suite
from periguru.sim.tasks.replay import replay

GENERATED = load_suite("generated")


def test_at_least_64_tasks_one_screen_each():
    assert len(GENERATED) >= 64
    assert len({t.id for t in GENERATED}) == len(GENERATED)
    assert all(len(t.app_spec().screens) == 1 for t in GENERATED)
    assert all(t.suite == "generated" and "generated" in t.tags for t in GENERATED)


def test_every_kind_of_task_is_dealt():
    kinds = {t.id.split(".", 1)[1] for t in GENERATED}
    assert kinds == set(KINDS)
    tags = {tag for t in GENERATED for tag in t.tags}
    for tag in ("list", "icon", "ordinal", "text", "scroll", "long_press", "popup", "drawer", "tabs", "checkbox"):
        assert tag in tags, tag


def test_screens_are_varied():
    themes = {t.theme for t in GENERATED}
    colors = {t.app_spec().color for t in GENERATED}
    layouts = {tuple(w.type for w in t.app_spec().screens["main"].body) for t in GENERATED}
    assert len(themes) >= 10 and len(colors) >= 8 and len(layouts) >= 20


def test_same_seed_same_tasks_other_seed_other_tasks():
    first, again, other = make_tasks(6, seed=11), make_tasks(6, seed=11), make_tasks(6, seed=12)
    assert [t.instruction for t in first] == [t.instruction for t in again]
    assert np.array_equal(first[3].new_phone().screenshot(), again[3].new_phone().screenshot())
    assert [t.instruction for t in first] != [t.instruction for t in other]


@pytest.mark.slow
def test_generation_does_not_depend_on_the_process_hash_seed():
    code = (
        "from periguru.sim.generated import make_tasks; "
        "print([(t.instruction, t.theme, t.success.source) for t in make_tasks(16, seed=3)])"
    )
    outputs = {
        subprocess.run(
            [sys.executable, "-c", code],
            capture_output=True,
            text=True,
            check=True,
            env={**os.environ, "PYTHONHASHSEED": str(hash_seed)},
        ).stdout
        for hash_seed in (1, 2)
    }
    assert len(outputs) == 1 and len(outputs.pop()) > 100


def test_generated_tasks_are_found_by_id():
    assert get_task(GENERATED[5].id) is GENERATED[5]


@pytest.mark.parametrize("task", GENERATED, ids=lambda t: t.id)
def test_reference_solution_solves_the_task(task):
    phone = task.new_phone()
    assert phone.theme_name == task.theme
    assert not task.is_solved(phone)
    assert replay(task, phone)


@pytest.mark.parametrize("task", GENERATED, ids=lambda t: t.id)
def test_reference_solution_works_at_another_resolution(task):
    phone = task.new_phone(size=(720, 1600))
    assert not task.is_solved(phone)
    assert replay(task, phone)
