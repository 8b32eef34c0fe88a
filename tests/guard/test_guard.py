"""The guard before actions that may not be undone: what it finds risky, what each mode does, and
the agent loop with it (fake stages in the process; the whole command in test_guard_command.py)."""

import json
import sys

import numpy as np
import pytest

from periguru.actions import Back, LongPress, Scroll, Tap, Text
from periguru.agent import Agent, AgentSettings, Stages
from periguru.elements import Element
from periguru.episode import REASONS, Outcome
from periguru.geometry import Box, Point
from periguru.guard.confirmers import TerminalConfirmer
from periguru.guard.guard import GUARD_LOG, ActionGuard, count_decisions
from periguru.guard.request import ConfirmRequest
from periguru.guard.risk import RISKY_WORDS, risk_of
from periguru.guard.settings import GuardSettings
from periguru.screen import Frame, Screen
from periguru.stages import PromptParts, Reply


def screen_of(*texts: str, icon_label: str = "") -> Screen:
    elements = [
        Element(i + 1, "Text", Box(40, 150 + 120 * i, 1040, 230 + 120 * i), text=t) for i, t in enumerate(texts)
    ]
    elements.append(Element(len(texts) + 1, "Icon", Box(900, 2000, 1000, 2100), label=icon_label))
    return Screen(
        image=np.zeros((2340, 1080, 3), np.uint8),
        width=1080,
        height=2340,
        elements=elements,
        order=[e.id for e in elements],
    )


def test_a_button_that_says_a_risky_word_is_risky_and_others_are_not():
    screen = screen_of("Pay now", "Settings", "Payment methods", "Sign out")
    assert "'Pay now'" in risk_of(Tap(1), screen, "look around", RISKY_WORDS)[0]
    assert risk_of(Tap(2), screen, "look around", RISKY_WORDS)[0] == ""
    assert risk_of(LongPress(3), screen, "look around", RISKY_WORDS)[0]  # payment: an inflection
    assert risk_of(Tap(4), screen, "look around", RISKY_WORDS)[0]  # two words
    assert (
        risk_of(Tap(Point(500, 190)), screen, "look around", RISKY_WORDS)[1] == "Pay now"
    )  # a point: what is under it


def test_headlines_and_messages_are_not_buttons():
    screen = screen_of("Police call for witnesses after the storm", "Council agrees to post new rules", "Post")
    assert risk_of(Tap(1), screen, "read the news", RISKY_WORDS)[0] == ""
    assert risk_of(Tap(2), screen, "read the news", RISKY_WORDS)[0] == ""
    assert risk_of(Tap(3), screen, "read the news", RISKY_WORDS)[0]
    counts = screen_of("0 posts", "1.2k orders")
    assert risk_of(Tap(1), counts, "", RISKY_WORDS)[0] == "" and risk_of(Tap(2), counts, "", RISKY_WORDS)[0] == ""


def test_ok_on_a_screen_that_says_delete_is_risky():
    screen = screen_of("Delete 3 photos?", "Cancel", "OK")
    why, target = risk_of(Tap(3), screen, "tidy the gallery", RISKY_WORDS)
    assert "confirms on a screen that says 'Delete'" in why and target == "OK"
    assert risk_of(Tap(2), screen, "tidy the gallery", RISKY_WORDS)[0] == ""


def test_an_unnamed_icon_is_risky_when_the_task_is():
    screen = screen_of("Anna", "Hello!")
    assert "the task says 'Send'" in risk_of(Tap(3), screen, "Send Anna a photo", RISKY_WORDS)[0]
    assert risk_of(Tap(3), screen, "Show Anna's photos", RISKY_WORDS)[0] == ""
    assert risk_of(Tap(2), screen_of("Anna", icon_label="send"), "Say hi", RISKY_WORDS)[0]  # the icon's label


def test_scrolling_going_back_and_typing_are_never_risky():
    screen = screen_of("Delete everything")
    for action in (Scroll("down"), Back(), Text("delete my account")):
        assert risk_of(action, screen, "delete my account", RISKY_WORDS) == ("", "")


def test_the_word_list_is_configurable():
    screen = screen_of("Book a table")
    assert risk_of(Tap(1), screen, "", RISKY_WORDS)[0] == ""
    assert risk_of(Tap(1), screen, "", ["book"])[0]


def guard(mode, answer=False, tmp_path=None):
    asked = []

    def confirm(request):
        asked.append(request)
        return answer

    return ActionGuard(GuardSettings(mode=mode), confirm, tmp_path), asked


def test_ask_mode_asks_and_a_no_is_a_denied_outcome(tmp_path):
    screen = screen_of("Pay now", "Cancel")
    g, asked = guard("ask", answer=False, tmp_path=tmp_path)
    outcome = g.review(Tap(1), screen, "buy the mug")
    assert asked[0].target == "Pay now" and "Pay now" in asked[0].question and asked[0].task == "buy the mug"
    assert not outcome.ok and outcome.reason == "denied" and "the user did not allow it" in outcome.feedback
    assert "denied" in REASONS
    assert json.loads((tmp_path / GUARD_LOG).read_text())["decision"] == "denied"
    yes, _ = guard("ask", answer=True)
    assert yes.review(Tap(1), screen, "buy the mug") is None
    assert g.review(Tap(2), screen, "buy the mug") is None and len(asked) == 1  # a safe tap: nobody is asked


def test_deny_allow_and_dry_run(tmp_path):
    screen = screen_of("Send", "Inbox")
    denied, asked = guard("deny")
    assert denied.review(Tap(1), screen, "").reason == "denied" and not asked
    allow, asked = guard("allow", tmp_path=tmp_path)
    assert allow.review(Tap(1), screen, "") is None and not asked
    assert allow.counts == {"would_ask": 1} and count_decisions(tmp_path) == 1
    dry, _ = guard("dry-run")
    shown = dry.review(Tap(2), screen, "")
    assert shown.ok and "dry run: Tap(2) was shown, not done" in shown.feedback
    assert "it would ask you first" in dry.review(Tap(1), screen, "").feedback


def test_a_simulated_actuator_gets_guard_simulated():
    g = ActionGuard(GuardSettings(mode="ask", simulated="allow"), lambda r: False, simulated=True)
    assert g.mode == "allow"


def test_the_terminal_confirmer_denies_with_a_clear_message_when_there_is_no_terminal(monkeypatch, capsys):
    request = ConfirmRequest("Tap(1)", "it touches 'Pay now', which says 'Pay'", "buy the mug", "Pay now")
    with open("/dev/null") as not_a_terminal:
        monkeypatch.setattr(sys, "stdin", not_a_terminal)
        assert TerminalConfirmer().confirm(request) is False
    assert "there is no terminal to ask: denied" in capsys.readouterr().err


# ---------------------------------------------------------------- in the loop, with fake stages


class OneScreen:
    def __init__(self, screen):
        self.screen = screen

    def capture(self):
        return Frame(self.screen.image)

    def rectify(self, frame):
        return frame.image

    def perceive(self, image):
        return self.screen

    def render(self, screen, history):
        return PromptParts(screen_text="\n".join(f"{e.id} {e.content}" for e in screen.walk()))

    def nearest(self, task, app=""):
        return []


class Replies:
    def __init__(self, *replies):
        self.replies, self.turn = list(replies), 0

    def decide(self, prompt):
        self.turn += 1
        return Reply(self.replies[min(self.turn, len(self.replies)) - 1])


class Recording:
    def __init__(self):
        self.performed = []

    def perform(self, action, screen):
        self.performed.append(action)
        return Outcome(True, changed=True)


def loop(replies, guard=None, **settings):
    one = OneScreen(screen_of("Pay now", "Cancel"))
    actuator = Recording()
    stages = Stages(one, one, one, one, one, Replies(*replies), actuator)
    return Agent(stages, AgentSettings(**settings), guard=guard), actuator


def test_a_denied_action_is_feedback_in_the_history_and_never_touched():
    g, _ = guard("ask", answer=False)
    agent, actuator = loop(["Function: Tap(1)", "Function: Tap(2)", "Function: Finish()"], g)
    episode = agent.run("buy the mug")
    assert actuator.performed == [Tap(2)]
    assert episode.steps[0].outcome.reason == "denied"
    assert "Tap(1) was not done" in episode.steps[1].prompt  # the LLM reads it next


@pytest.mark.parametrize("with_guard", [False, True])
def test_dry_run_plans_and_shows_each_action_and_never_touches(with_guard):
    g = guard("ask")[0] if with_guard else None
    agent, actuator = loop(["Function: Tap(2)", "Function: Tap(1)", "Function: Finish()"], g, dry_run=True)
    if g:
        g.mode = "dry-run"  # as periguru.guard.build does for agent.dry_run=true
    episode = agent.run("buy the mug")
    assert actuator.performed == [] and episode.result == "finished"
    assert [s.outcome.feedback.split(" was")[0] for s in episode.steps[:2]] == ["dry run: Tap(2)", "dry run: Tap(1)"]
