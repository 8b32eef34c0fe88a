"""A whole episode on the simulated phone with the litellm backend talking HTTP to a local server:
unusable replies become feedback in the next prompt, and the same one three times ends it."""

import pytest
from hydra import compose, initialize_config_module
from openai_stub import Answer, OpenAIStub, chat_completion

from periguru.runner import run_task


@pytest.mark.slow
def test_bad_replies_become_feedback_and_three_identical_ones_end_the_episode(tmp_path, key):
    answers = [
        Answer(chat_completion("I would like to help!")),  # no function at all
        Answer(chat_completion(None, tool=("tap", {"id": 9999}))),  # an id not on the screen
        Answer(chat_completion("Function: Fly(3)")),
    ]  # garbage, then the same again
    with OpenAIStub(*answers) as stub:
        with initialize_config_module("periguru.conf", version_base=None):
            cfg = compose(
                "periguru",
                overrides=[
                    "task.id=headlines.open_third",
                    "+llm=local-openai",
                    f"llm.api_base={stub.url}",
                    "llm.model=openai/stub",
                    f"llm.api_key_env={key}",
                    "llm.mode=tools",
                    "agent.max_steps=8",
                ],
            )
        episode = run_task(cfg, tmp_path, quiet=True)
    feedback = [s.outcome.feedback for s in episode.steps]
    assert "no function call found" in feedback[0]
    assert "there is no element 9999" in feedback[1]
    assert episode.result == "failed" and "the same unusable reply 3 times" in episode.reason
    assert len(episode.steps) == 5 and len(stub.requests) == 5
    second_prompt = stub.requests[1]["messages"][-1]["content"]
    assert "no function call found" in second_prompt
