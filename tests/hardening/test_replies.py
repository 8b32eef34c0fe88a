"""LLM replies that are long, unclosed, nested, quoted or aim off the screen: each is parsed in
linear time (or refused at a named bound) and never becomes a touch somewhere else."""

from __future__ import annotations

import pytest
from hardening_helpers import RecordingActuatorFake, ScriptedLlmFake, Still, screen, time_limit

from periguru.actions import MAX_ID_DIGITS, MAX_REPLY_CHARS, ActionParseError, Finish, Tap, Text, parse_action
from periguru.agent import Agent, AgentSettings, Stages
from periguru.episode import REASONS
from periguru.errors import BadTargetError
from periguru.screen import Screen
from periguru.targets import ElementTargets

# (reply, what it must give: an Action, or the ActionParseError's reason)
LONG_REPLIES = {
    "unclosed calls": "Tap(" * 25_000,
    "unclosed calls with quotes": "Tap('" * 20_000,
    "unclosed quote in a call": 'Text("' + "a" * 150_000,
    "open brackets": "(" * 100_000,
    "quotes": '"' * 100_000,
    "backslashes in a call": "Text(" + "\\" * 100_000,
    "code fences": "```" * 30_000,
    "call words without brackets": "tap " * 40_000,
    "spaces in a call": "Tap(" + " " * 100_000 + "x)",
    "lines before a call": "\n" * 100_000 + "Tap(5)",
    "nested calls": "Tap(" * 5_000 + "5" + ")" * 5_000,
    "labels": "Function: " * 15_000 + "Back()",
    "blank lines then a word": "\n" * 100_000 + "x",
    "spaces around an id": "Tap(" + " " * 50_000 + "5" + " " * 50_000 + ")",
    "digits as an id": "Tap(" + "9" * 5_000 + ")",
    "a huge cell": "Tap(" + "9" * 5_000 + ', "top")',
    "over the bound": "Tap(5) " * (MAX_REPLY_CHARS // 7 + 1),
}


@pytest.mark.parametrize("name", LONG_REPLIES)
def test_a_long_or_broken_reply_is_handled_in_time(name):
    reply = LONG_REPLIES[name]
    with time_limit():
        try:
            action = parse_action(reply)
        except ActionParseError as error:
            assert error.reason in REASONS and str(error)
            assert len(str(error)) < 1_000  # the feedback quotes at most a short piece of the reply
            return
    assert action is not None


def test_named_bounds_say_what_they_are():
    with pytest.raises(ActionParseError, match=f"more than the {MAX_REPLY_CHARS}"):
        parse_action(LONG_REPLIES["over the bound"])
    with pytest.raises(ActionParseError, match=f"at most {MAX_ID_DIGITS} digits") as caught:
        parse_action(LONG_REPLIES["digits as an id"])
    assert caught.value.reason == "bad_target"
    with pytest.raises(ActionParseError, match="must be a number"):  # the outer call holds the others
        parse_action(LONG_REPLIES["nested calls"])
    assert parse_action(LONG_REPLIES["lines before a call"]) == Tap(5)


QUOTED = [
    "```Tap(9)```",
    "```python\nFinish()\n```",
    "a ``` b",
    "Function: Back()",
    "it's",
    "(",
    ")",
    "\\",
    '"',
    "“quoted”",
    "Tap(3)",
    "```",
    "`",
    "line\nbreak",
]


@pytest.mark.parametrize("text", QUOTED)
def test_quoted_text_is_typed_exactly(text):
    import json

    assert parse_action(f"Text({json.dumps(text)})") == Text(text)
    assert parse_action(f"Thought: type it.\nFunction: Text({json.dumps(text)})") == Text(text)


def test_fences_outside_quotes_are_still_stripped():
    assert parse_action("```Tap(5)```") == Tap(5)
    assert parse_action("```python\nTap(5)\n```") == Tap(5)
    assert parse_action("I'm not sure. Tap(I'm lost) Tap(5)") == Tap(5)


OFF_SCREEN = [
    "Tap(x=1e99, y=1e99)",
    "Tap(x=-5, y=100)",
    "Tap(x=100, y=-0.5)",
    "Tap(x=1080, y=100)",
    "Tap(x=100, y=2340)",
    "Tap(x=nan, y=100)",
    "Tap(x=inf, y=100)",
    "Long_press(x=1e308, y=1)",
    "Tap(-1, 1e999)",
]


@pytest.mark.parametrize("reply", OFF_SCREEN)
def test_a_point_off_the_screen_is_refused_not_clamped(reply):
    action = parse_action(reply)
    with pytest.raises(BadTargetError, match="not on the screen"):
        ElementTargets().resolve(action, screen())


def test_the_agent_gives_bad_target_feedback_and_touches_nothing():
    replies = OFF_SCREEN + ["Tap(" + "9" * 5000 + ")", "Finish()"]
    actuator, still = RecordingActuatorFake(), Still()
    stages = Stages(
        camera=still,
        rectifier=still,
        perception=still,
        formatter=still,
        retriever=still,
        llm=ScriptedLlmFake(replies),
        actuator=actuator,
    )
    with time_limit():
        episode = Agent(stages, AgentSettings(max_steps=20, max_failures=20)).run("open the menu")
    assert actuator.performed == []
    assert [s.outcome.reason for s in episode.steps[:-1]] == ["bad_target"] * (len(replies) - 1)
    assert isinstance(episode.steps[-1].action, Finish)
    assert all("parse" in s.timings for s in episode.steps)  # the parse is timed in every step


def test_the_simulated_phone_is_not_touched_off_screen():
    from periguru.plugins import get_registry
    from periguru.session import Session
    from periguru.sim.runtime.phone import Phone

    phone = Phone("news")
    actuator = get_registry().create("actuator", {"name": "direct"}, Session(run_dir=".", phone=phone))
    perceived = Screen(image=None, width=1080, height=2340, elements=[])
    for reply in OFF_SCREEN:
        outcome = actuator.perform(parse_action(reply), perceived)
        assert (outcome.ok, outcome.reason) == (False, "bad_target")
    assert phone.state["taps"] == 0 and phone.state["screen"] == "home"


def test_a_10000_character_text_is_refused_at_once_and_a_long_value_lays_out_in_time():
    from periguru.plugins import get_registry
    from periguru.session import Session
    from periguru.sim.plugins.direct import MAX_TEXT_CHARS
    from periguru.sim.runtime.phone import Phone

    phone = Phone("shop")
    actuator = get_registry().create("actuator", {"name": "direct"}, Session(run_dir=".", phone=phone))
    with time_limit():
        outcome = actuator.perform(Text("a" * 10_000), Screen(image=None, width=1080, height=2340, elements=[]))
        assert (outcome.ok, outcome.reason) == (False, "cannot_type")
        assert f"at most {MAX_TEXT_CHARS}" in outcome.feedback
        for value in ("a" * 10_000, "word " * 2_000, "•" * 10_000):
            long_field = Phone("shop", state={"query": value})
            assert long_field.render().shape == (2340, 1080, 3)
