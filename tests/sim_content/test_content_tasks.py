"""The 36 single-step and 36 multi-step tasks: counts, lengths, coverage, and that every
reference solution, replayed as touches through the `direct` actuator, solves its task."""

from __future__ import annotations

import statistics

import pytest

from periguru.sim.spec.apps import app_ids
from periguru.sim.tasks import load_suite
from periguru.sim.tasks.replay import replay

SINGLE = load_suite("single")
MULTI = load_suite("multi")
TASKS = SINGLE + MULTI
EXTRA = load_suite("extra")  # more tasks on the same apps, outside the paper's 36 + 36
REQUIRED_TAGS = ("list", "icon", "ordinal", "text", "scroll", "long_press", "back", "popup")


def test_counts_match_the_paper():
    assert len(SINGLE) == 36
    assert len(MULTI) == 36


def test_multi_step_tasks_average_about_three_and_a_half_steps():
    mean = statistics.mean(t.optimal_steps for t in MULTI)
    assert 3.3 <= mean <= 3.7, mean
    assert all(t.optimal_steps == 1 for t in SINGLE)
    assert all(2 <= t.optimal_steps <= 7 for t in MULTI)


def test_every_app_has_single_and_multi_tasks():
    for app in app_ids():
        assert any(t.app == app for t in SINGLE), app
        assert any(t.app == app for t in MULTI), app


def test_every_required_kind_of_task_is_represented():
    tags = {tag for t in TASKS for tag in t.tags}
    missing = [tag for tag in REQUIRED_TAGS if tag not in tags]
    assert not missing


def test_instructions_are_distinct_sentences():
    instructions = [t.instruction for t in TASKS + EXTRA]
    assert len(set(instructions)) == len(instructions)
    assert all(len(i.split()) >= 3 for i in instructions)


@pytest.mark.parametrize("task", TASKS + EXTRA, ids=lambda t: t.id)
def test_reference_solution_solves_the_task(task):
    phone = task.new_phone()
    assert not task.is_solved(phone), "the predicate is already true at the start"
    assert replay(task, phone), "the predicate is still false after the reference solution"


@pytest.mark.parametrize("task", TASKS, ids=lambda t: t.id)
def test_reference_solution_works_at_another_resolution_and_theme(task):
    phone = task.new_phone(theme="forest-dark", size=(720, 1600))
    assert not task.is_solved(phone)
    assert replay(task, phone)
