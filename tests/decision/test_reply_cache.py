"""Replies cached on disk under (backend, model, prompt, image); replay reads only the cache."""

import numpy as np
import pytest
from screens import prompt_for, settings

from periguru.errors import PeriguruError
from periguru.llms.heuristic import HeuristicLlm
from periguru.llms.replay import ReplayLlm, ReplayMiss
from periguru.llms.reply_cache import CachedLlm, cached, reply_key
from periguru.plugins import get_registry
from periguru.stages import Reply


class Counting:
    def __init__(self):
        self.calls = 0

    def decide(self, prompt):
        self.calls += 1
        return HeuristicLlm().decide(prompt)


def test_a_second_identical_prompt_is_answered_from_disk(tmp_path):
    inner = Counting()
    llm = cached(inner, tmp_path, backend="heuristic", model="heuristic")
    prompt = prompt_for("Turn on Wi-Fi", settings())
    first, second = llm.decide(prompt), llm.decide(prompt)
    assert inner.calls == 1 and (first.cached, second.cached) == (False, True)
    assert second.text == first.text and second.backend == "heuristic"
    assert len(list(tmp_path.rglob("*.json"))) == 1


def test_the_key_covers_backend_model_prompt_text_and_image_bytes():
    prompt = prompt_for("Turn on Wi-Fi", settings())
    keys = {
        reply_key("litellm", "gpt-4o", prompt),
        reply_key("litellm", "gpt-4o-mini", prompt),
        reply_key("heuristic", "gpt-4o", prompt),
        reply_key("litellm", "gpt-4o", prompt_for("Turn on Bluetooth", settings())),
    }
    image = np.zeros((8, 4, 3), np.uint8)
    prompt.image = image
    keys.add(reply_key("litellm", "gpt-4o", prompt))
    image[0, 0, 0] = 1
    keys.add(reply_key("litellm", "gpt-4o", prompt))
    assert len(keys) == 6


def test_replay_answers_a_recorded_run_and_fails_clearly_on_a_miss(tmp_path):
    recorded = cached(Counting(), tmp_path, backend="litellm", model="openai/gpt-4o")
    prompt = prompt_for("Turn on Wi-Fi", settings())
    original = recorded.decide(prompt)
    replay = get_registry().create("llm", {"name": "replay", "cache_dir": str(tmp_path)})
    again = replay.decide(prompt)
    assert (again.text, again.cached) == (original.text, True)
    with pytest.raises(ReplayMiss, match="no cached reply of litellm/openai/gpt-4o.*differs from the recorded run"):
        replay.decide(prompt_for("Turn on Bluetooth", settings()))


def test_replay_refuses_an_empty_cache_and_asks_which_of_several(tmp_path):
    with pytest.raises(PeriguruError, match="holds no replies"):
        ReplayLlm(cache_dir=str(tmp_path))
    prompt = prompt_for("Turn on Wi-Fi", settings())
    cached(Counting(), tmp_path, "litellm", "gpt-4o").decide(prompt)
    cached(Counting(), tmp_path, "local", "smollm2").decide(prompt)
    with pytest.raises(PeriguruError, match="several backends.*litellm/gpt-4o.*local/smollm2"):
        ReplayLlm(cache_dir=str(tmp_path))
    assert ReplayLlm(cache_dir=str(tmp_path), backend="local", model="smollm2").decide(prompt).cached
    with pytest.raises(PeriguruError, match="no replies of litellm/gpt-5"):
        ReplayLlm(cache_dir=str(tmp_path), backend="litellm", model="gpt-5")


def test_replay_is_not_wrapped_twice_and_usage_survives(tmp_path):
    class Paid:
        def decide(self, prompt):
            from periguru.episode import Usage

            return Reply("Function: Back()", Usage(900, 40, 0.0031), backend="litellm")

    prompt = prompt_for("Go back", settings())
    cached(Paid(), tmp_path, "litellm", "gpt-4o").decide(prompt)
    replay = ReplayLlm(cache_dir=str(tmp_path))
    assert cached(replay, tmp_path, "replay") is replay
    heuristic = HeuristicLlm()
    assert cached(heuristic, tmp_path, "heuristic") is heuristic, "a stateful backend is never answered from disk"
    assert isinstance(cached(Paid(), tmp_path, "litellm"), CachedLlm)
    assert replay.decide(prompt).usage.to_dict() == {"prompt_tokens": 900, "completion_tokens": 40, "cost": 0.0031}
