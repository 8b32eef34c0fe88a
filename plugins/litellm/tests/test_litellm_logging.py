"""The logs of a real run against the loopback stub: litellm and httpx say nothing below WARNING
unless asked for with hydra.verbose, and then each of their lines appears once."""

import subprocess
import sys

import pytest
from openai_stub import Answer, OpenAIStub, chat_completion


def run_against(stub, tmp_path, *overrides):
    command = [
        sys.executable,
        "-m",
        "periguru.cli",
        "+llm=local-openai",
        f"llm.api_base={stub.url}",
        "llm.model=openai/stub",
        "agent.max_steps=1",
        f"hydra.run.dir={tmp_path / 'run'}",
        *overrides,
    ]
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    assert result.returncode in (0, 1), result.stderr[-3000:]  # 1: the stub's Finish() leaves the task undone
    return result.stdout + result.stderr


@pytest.mark.slow
def test_a_plain_run_prints_its_steps_and_no_library_chatter(tmp_path):
    with OpenAIStub(Answer(chat_completion("Function: Finish()"))) as stub:
        output = run_against(stub, tmp_path)
    assert len(stub.requests) == 1 and "step  1 ok  Finish()" in output
    assert "LiteLLM" not in output and "HTTP Request" not in output


@pytest.mark.slow
def test_hydra_verbose_litellm_prints_each_litellm_line_once(tmp_path):
    with OpenAIStub(Answer(chat_completion("Function: Finish()"))) as stub:
        output = run_against(stub, tmp_path, "hydra.verbose=litellm")
    assert len(stub.requests) == 1
    assert output.count("LiteLLM completion() model= stub") == 1
    assert "HTTP Request" not in output  # httpx is another family: hydra.verbose=[litellm,httpx]
