"""The litellm backend over real HTTP against an OpenAI-compatible server on 127.0.0.1."""

import base64
import io

import pytest
from openai_stub import Answer, OpenAIStub, chat_completion
from PIL import Image

from periguru.actions import ActionParseError, Scroll, Tap, Text, parse_action
from periguru.errors import PeriguruError
from periguru_litellm.backend import LitellmLlm, import_litellm


def backend(stub, key, **params):
    params = {
        "model": "openai/gpt-4o",
        "api_base": stub.url,
        "api_key_env": key,
        "retries": 0,
        "backoff_s": 0.01,
        "timeout_s": 10.0,
        **params,
    }
    return LitellmLlm(**params)


@pytest.mark.slow
def test_tool_call_becomes_the_function_line_with_tokens_and_cost(prompt, key):
    answer = chat_completion(
        "Observation: the Wi-Fi row.\nThought: it is off.\nAction: tap the switch.",
        tool=("tap", {"id": 6}),
        prompt_tokens=1000,
        completion_tokens=50,
    )
    with OpenAIStub(Answer(answer)) as stub:
        reply = backend(stub, key).decide(prompt)
    assert parse_action(reply.text) == Tap(6)
    assert reply.text.startswith("Observation: the Wi-Fi row.")
    request = stub.requests[0]
    assert {t["function"]["name"] for t in request["tools"]} == {
        "tap",
        "long_press",
        "text",
        "scroll",
        "back",
        "finish",
    }
    assert request["model"] == "gpt-4o"
    assert [m["role"] for m in request["messages"]] == ["system", "user"]
    assert stub.headers[0]["authorization"] == "Bearer sk-test-123"
    assert (reply.usage.prompt_tokens, reply.usage.completion_tokens) == (1000, 50)
    info = import_litellm().get_model_info("gpt-4o")
    expected = 1000 * info["input_cost_per_token"] + 50 * info["output_cost_per_token"]
    assert reply.usage.cost == pytest.approx(expected) and reply.usage.cost > 0


def test_plain_text_mode_sends_no_tools_and_reads_the_call_from_the_text(prompt, key):
    answer = chat_completion('Thought: the search box is focused.\nFunction: Text("cheap flights")')
    with OpenAIStub(Answer(answer)) as stub:
        reply = backend(stub, key, mode="text").decide(prompt)
    assert "tools" not in stub.requests[0]
    assert parse_action(reply.text) == Text("cheap flights")


def test_screenshot_is_sent_only_when_use_image_is_on(prompt, key):
    with OpenAIStub(Answer(chat_completion('Function: Scroll("down")'))) as stub:
        backend(stub, key, use_image=True, image_max_side=390).decide(prompt)
        backend(stub, key, use_image=False).decide(prompt)
    with_image, without = (r["messages"][-1]["content"] for r in stub.requests)
    assert [part["type"] for part in with_image] == ["text", "image_url"]
    assert with_image[0]["text"] == prompt.text
    url = with_image[1]["image_url"]["url"]
    assert url.startswith("data:image/png;base64,")
    picture = Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1])))
    assert picture.size == (180, 390)
    assert without == prompt.text


def test_server_errors_are_retried_with_backoff(prompt, key):
    with OpenAIStub(
        Answer(status=500), Answer(status=503), Answer(chat_completion('Function: Scroll("down")'))
    ) as stub:
        reply = backend(stub, key, retries=2).decide(prompt)
    assert len(stub.requests) == 3
    assert parse_action(reply.text) == Scroll("down")


def test_a_refused_request_is_not_retried_and_says_why(prompt, key):
    refusal = {"error": {"message": "Incorrect API key provided", "type": "invalid_request_error"}}
    with OpenAIStub(Answer(refusal, status=401)) as stub, pytest.raises(PeriguruError, match="401") as caught:
        backend(stub, key, retries=3).decide(prompt)
    assert len(stub.requests) == 1
    assert "Incorrect API key" in str(caught.value)


@pytest.mark.slow
def test_a_server_that_does_not_answer_in_time_fails_after_the_retries(prompt, key):
    with (
        OpenAIStub(Answer(chat_completion("Function: Back()"), delay_s=3.0)) as stub,
        pytest.raises(PeriguruError, match="no answer after 2 tries"),
    ):
        backend(stub, key, timeout_s=0.4, retries=1).decide(prompt)
    assert len(stub.requests) == 2


def test_a_wrong_tool_call_gives_a_reply_the_parser_rejects_with_advice(prompt, key):
    with OpenAIStub(
        Answer(chat_completion(None, tool=("fly", {"to": "moon"}))),
        Answer(chat_completion(None, tool=("tap", {"x": 3}))),
    ) as stub:
        llm = backend(stub, key)
        unknown, wrong = llm.decide(prompt), llm.decide(prompt)
    with pytest.raises(ActionParseError, match="no function call found"):
        parse_action(unknown.text)
    with pytest.raises(ActionParseError, match="does not take x"):
        parse_action(wrong.text)


def test_a_local_server_needs_no_key(prompt, monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    with OpenAIStub(Answer(chat_completion("Function: Finish()"))) as stub:
        reply = LitellmLlm(model="openai/smollm", api_base=stub.url, mode="text").decide(prompt)
    assert reply.text == "Function: Finish()"
    assert reply.usage.cost == 0.0
