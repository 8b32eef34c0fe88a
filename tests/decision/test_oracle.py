"""The oracle on the simulated phone: it follows the reference solution through the perceived
elements that cover the ground-truth targets, and says it is evaluation-only."""

import pytest
from hydra import compose, initialize_config_module

from periguru.actions import Cell
from periguru.errors import PeriguruError
from periguru.geometry import Box
from periguru.llms.oracle import NOTICE, OracleLlm, best_cell
from periguru.plugins import get_registry
from periguru.runner import run_task
from periguru.session import Session
from periguru.sim.tasks import load_suite
from periguru.targets import GridTargets


def run(task_id, tmp_path, *overrides):
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=[f"task.id={task_id}", "+llm=oracle", *overrides])
    return run_task(cfg, tmp_path, quiet=True)


@pytest.mark.slow
def test_the_oracle_solves_a_multi_step_task_with_typing_through_perception(tmp_path):
    task = next(t for t in load_suite("multi") if any(s.kind == "text" for s in t.solution))
    typed = next(s.text for s in task.solution if s.kind == "text")
    episode = run(task.id, tmp_path)
    assert episode.success, episode.reason
    calls = [s.reply.splitlines()[-1] for s in episode.steps]
    assert f'Function: Text("{typed}")' in calls and calls[-1] == "Function: Finish()"
    assert len(calls) == len(task.solution) + 1
    assert all(s.reply.startswith(NOTICE) for s in episode.steps)


def test_the_oracle_refuses_to_run_without_a_simulated_task():
    with pytest.raises(PeriguruError, match="evaluation only.*task.id"):
        get_registry().create("llm", {"name": "oracle"}, Session(run_dir="."))
    with pytest.raises(PeriguruError, match="evaluation only"):
        OracleLlm(None)


def test_on_a_grid_the_oracle_picks_the_cell_area_that_lands_on_the_target():
    # a 1080x2340 screen under a 6-column grid: cells 180 px wide, 13 rows of 180 px
    cell = best_cell(Box(370, 400, 430, 440), GridTargets(rows=13, columns=6, width=1080, height=2340))
    assert cell == Cell(15, "top-left")
