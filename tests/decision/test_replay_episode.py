"""A whole episode recorded through the reply cache, then rerun by `replay` with no backend at all."""

import pytest
from hydra import compose, initialize_config_module

from periguru.agent import Agent
from periguru.assembly import agent_settings, build_stages
from periguru.llms.reply_cache import cache_identity, cached
from periguru.runner import open_task
from periguru.session import Session


def episode(tmp_path, cache_dir, *overrides, wrap=True):
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=["task.id=headlines.open_third", *overrides])
    task, phone = open_task(cfg)
    stages = build_stages(cfg, Session(run_dir=tmp_path, phone=phone, task=task))
    if wrap:
        stages.llm = cached(stages.llm, cache_dir, *cache_identity(cfg.llm))
    result = Agent(stages, agent_settings(cfg)).run(task.instruction, task.id, task.app)
    return result, stages.llm, task.is_solved(phone)


@pytest.mark.slow
def test_a_replayed_episode_repeats_the_recorded_one_without_calling_a_backend(tmp_path):
    cache = tmp_path / "replies"
    recorded, llm, solved = episode(tmp_path / "a", cache, "+llm=oracle")
    assert solved and llm.misses == len(recorded.steps) and llm.hits == 0
    replayed, _, solved_again = episode(tmp_path / "b", cache, "+llm=replay", f"llm.cache_dir={cache}", wrap=False)
    assert solved_again
    assert [s.reply for s in replayed.steps] == [s.reply for s in recorded.steps]
    missed, _, _ = episode(
        tmp_path / "c", cache, "+llm=replay", f"llm.cache_dir={cache}", "phone.theme=dark", wrap=False
    )
    assert missed.result == "error" and "no cached reply of oracle/oracle" in missed.reason
