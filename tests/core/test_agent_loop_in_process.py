"""The agent loop in the process, with small fake stages: how an episode ends, what each step's
outcome says (feedback for the LLM, `reason` for code), and what the backend is given."""

from dataclasses import dataclass, field

import numpy as np
import pytest

from periguru.actions import Action, Cell, Finish, Scroll, Tap
from periguru.agent import Agent, AgentSettings, Stages
from periguru.elements import Element
from periguru.episode import Outcome, Step
from periguru.errors import PeriguruError
from periguru.geometry import Box, Point
from periguru.llms.heuristic import HeuristicLlm
from periguru.screen import Frame, Screen
from periguru.stages import Example, Prompt, PromptParts, Reply, StatefulLlm
from periguru.targets import ElementTargets, GridTargets, Targets


def settings_screen() -> Screen:
    texts = ["Settings", "Wi-Fi", "Bluetooth", "Display", "Battery"]
    elements = [
        Element(i + 1, "Text", Box(40, 150 + 120 * i, 1040, 230 + 120 * i), text=t) for i, t in enumerate(texts)
    ]
    return Screen(
        image=np.zeros((2340, 1080, 3), np.uint8),
        width=1080,
        height=2340,
        elements=elements,
        order=[e.id for e in elements],
    )


class FakeCamera:
    def capture(self) -> Frame:
        return Frame(np.zeros((2340, 1080, 3), np.uint8), source="fake")


class FakeRectifier:
    def rectify(self, frame: Frame) -> np.ndarray:
        return frame.image


@dataclass
class FakePerception:
    """The same perceived screen every step (a fresh copy, as real perception makes)."""

    make: object = settings_screen

    def perceive(self, image: np.ndarray) -> Screen:
        return self.make()


@dataclass
class FakeFormatter:
    targets: Targets = field(default_factory=ElementTargets)

    def render(self, screen: Screen, history: list[Step]) -> PromptParts:
        return PromptParts(screen_text="\n".join(f"{e.id} {e.content}" for e in screen.walk()), targets=self.targets)


@dataclass
class FakeRetriever:
    asked: int = 0

    def nearest(self, task: str, app: str = "") -> list[Example]:
        self.asked += 1
        return [Example("Open Display", "settings", ['Tap "Display"', "Finish"])]


@dataclass
class FakeLlm:
    """Answers with its replies in turn (then the last one again) and keeps every prompt it saw."""

    replies: list[str]
    prompts: list[Prompt] = field(default_factory=list)
    started: list[str] = field(default_factory=list)

    def start(self, task: str) -> None:
        self.started.append(task)

    def decide(self, prompt: Prompt) -> Reply:
        self.prompts.append(prompt)
        return Reply(self.replies[min(len(self.prompts), len(self.replies)) - 1], backend="fake")


@dataclass
class FakeActuator:
    """Performs nothing; answers with `outcome(action)` and keeps the actions it was given."""

    outcome: object = lambda action: Outcome(True, "", changed=True)
    performed: list[Action] = field(default_factory=list)

    def perform(self, action: Action, screen: Screen) -> Outcome:
        self.performed.append(action)
        return self.outcome(action)


def agent(llm, actuator=None, formatter=None, retriever=None, perception=None, **settings) -> Agent:
    stages = Stages(
        camera=FakeCamera(),
        rectifier=FakeRectifier(),
        perception=perception or FakePerception(),
        formatter=formatter or FakeFormatter(),
        retriever=retriever or FakeRetriever(),
        llm=llm,
        actuator=actuator or FakeActuator(),
    )
    return Agent(stages, AgentSettings(**settings))


def test_finish_ends_the_episode_and_is_not_performed():
    actuator = FakeActuator()
    episode = agent(FakeLlm(["Function: Tap(2)", "Function: Finish()"]), actuator).run("Turn on Wi-Fi")
    assert (episode.result, len(episode.steps)) == ("finished", 2)
    assert actuator.performed == [Tap(2)]
    assert episode.steps[0].outcome.feedback == "done: Tap(2)" and episode.steps[0].outcome.changed is True
    assert episode.steps[1].outcome == Outcome(True, "finished")


def test_the_step_limit_ends_an_episode_without_finish():
    episode = agent(FakeLlm(['Function: Scroll("down")']), max_steps=3).run("Find the ringtone")
    assert (episode.result, len(episode.steps)) == ("step_limit", 3)
    assert "no Finish() within 3 steps" in episode.reason


def test_failures_in_a_row_end_the_episode():
    missed = FakeActuator(lambda action: Outcome(False, "the touch did not register", reason="missed"))
    episode = agent(FakeLlm(["Function: Tap(2)", "Function: Tap(3)"]), missed, max_failures=2).run("Turn on Wi-Fi")
    assert (episode.result, len(episode.steps)) == ("failed", 2)
    assert "2 failed steps in a row" in episode.reason and "did not register" in episode.reason
    assert [s.outcome.reason for s in episode.steps] == ["missed", "missed"]


def test_the_same_unusable_reply_three_times_ends_the_episode_before_any_touch():
    actuator = FakeActuator()
    episode = agent(FakeLlm(["Tap(the big one)"]), actuator).run("Turn on Wi-Fi")
    assert episode.result == "failed" and "same unusable reply 3 times" in episode.reason
    assert len(episode.steps) == 3 and actuator.performed == []
    assert all(s.action is None and s.outcome.reason == "unusable_reply" for s in episode.steps)


def test_an_unknown_id_is_feedback_that_reaches_the_next_prompt():
    actuator, llm = FakeActuator(), FakeLlm(["Function: Tap(99)", "Function: Tap(2)", "Function: Finish()"])
    episode = agent(llm, actuator).run("Turn on Wi-Fi")
    first = episode.steps[0].outcome
    assert not first.ok and first.reason == "no_element"
    assert first.feedback == "there is no element 99 on this screen (ids on this screen run from 1 to 5)"
    assert actuator.performed == [Tap(2)], "an unknown id never reaches the actuator"
    assert "1. Tap(99) -> there is no element 99" in llm.prompts[1].text
    assert "2. Tap(2) -> done: Tap(2)" in llm.prompts[2].text


def test_grid_targets_become_points_and_a_cell_off_the_grid_is_a_bad_target():
    grid = GridTargets(rows=13, columns=6, width=1080, height=2340)
    actuator = FakeActuator()
    llm = FakeLlm(["Function: Tap(80)", 'Function: Tap(8, "top-left")', "Function: Finish()"])
    episode = agent(llm, actuator, formatter=FakeFormatter(grid)).run("Turn on Wi-Fi")
    assert episode.steps[0].outcome.reason == "bad_target" and "no grid cell 80" in episode.steps[0].outcome.feedback
    assert actuator.performed == [Tap(Point(225, 225))]
    assert all(p.targets == grid for p in llm.prompts)
    assert episode.steps[1].action == Tap(Cell(8, "top-left")), "the step records the action as the reply said it"


def test_a_stage_error_from_the_actuator_is_an_outcome_with_reason_error():
    def broken(action):
        raise PeriguruError("the fake arm is unplugged")

    episode = agent(FakeLlm(["Function: Tap(2)", "Function: Finish()"]), FakeActuator(broken)).run("Turn on Wi-Fi")
    outcome = episode.steps[0].outcome
    assert (outcome.ok, outcome.feedback, outcome.reason) == (False, "the fake arm is unplugged", "error")
    assert outcome.to_dict()["reason"] == "error" and episode.result == "finished"


def test_the_retriever_is_asked_once_per_episode_and_its_example_is_in_every_prompt():
    retriever, llm = FakeRetriever(), FakeLlm(['Function: Scroll("down")'])
    looper = agent(llm, retriever=retriever, max_steps=4)
    looper.run("Open Display")
    assert retriever.asked == 1
    assert all(p.example is not None and "A similar task solved before" in p.text for p in llm.prompts)
    looper.run("Open Battery")
    assert retriever.asked == 2, "a new episode asks again"


def test_a_stateful_backend_is_started_once_per_episode_before_it_decides():
    llm = FakeLlm(["Function: Finish()"])
    assert isinstance(llm, StatefulLlm)
    looper = agent(llm)
    looper.run("Open Display")
    looper.run("Open Battery")
    assert llm.started == ["Open Display", "Open Battery"] and len(llm.prompts) == 2


def test_the_backend_gets_the_screen_of_every_earlier_step_whatever_keep_screens_says():
    for keep in (True, False):
        llm = FakeLlm(['Function: Scroll("down")'])
        episode = agent(llm, max_steps=3, keep_screens=keep).run("Find the ringtone")
        assert [len(p.screens) for p in llm.prompts] == [0, 1, 2]
        last = llm.prompts[-1]
        assert last.screen_before(last.history[1]).ids() == [1, 2, 3, 4, 5]
        assert all(s.image is None for s in last.screens), "the pictures are not kept"
        assert all((s.screen is not None) == keep for s in episode.steps), "keep_screens is only for the record"


@pytest.mark.parametrize("task", ["Change the ringtone", "Open Bluetooth", "Open Display, then go back"])
def test_keep_screens_on_or_off_gives_the_heuristic_the_same_actions(task):
    def stuck(action):  # a screen that never moves: the heuristic must see that from the screens
        return (
            Outcome(True, "nothing moved: the screen cannot scroll down here", changed=False, reason="cannot_scroll")
            if isinstance(action, Scroll)
            else Outcome(True, "", changed=True)
        )

    runs = {}
    for keep in (True, False):
        episode = agent(HeuristicLlm(), FakeActuator(stuck), keep_screens=keep).run(task)
        runs[keep] = [s.action for s in episode.steps]
    assert runs[True] == runs[False]
    if task == "Change the ringtone":  # the scroll moved nothing, so it stops after one
        assert runs[True] == [Scroll("down"), Finish()]


def test_outcome_reasons_are_recorded_in_the_episode():
    outcomes = iter([Outcome(True, "nothing changed on the screen", changed=False, reason="nothing_changed")])
    llm = FakeLlm(["Function: Tap(2)", "no call here", "Function: Tap(42)", "Function: Finish()"])
    episode = agent(llm, FakeActuator(lambda action: next(outcomes))).run("Turn on Wi-Fi")
    recorded = [s.to_dict()["outcome"] for s in episode.steps]
    assert [o.get("reason", "") for o in recorded] == ["nothing_changed", "unusable_reply", "no_element", ""]
    assert recorded[0]["changed"] is False
    assert Step.from_dict(episode.steps[0].to_dict()).outcome.reason == "nothing_changed"
