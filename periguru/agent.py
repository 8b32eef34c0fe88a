"""The loop: observe → perceive → prompt → decide → parse → act → record the outcome."""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Callable

from .actions import ActionParseError, Finish, LongPress, Scroll, Tap, format_action, parse_action
from .episode import Episode, Outcome, Step
from .errors import PeriguruError
from .prompt import build_prompt
from .recorder import EpisodeRecorder
from .screen import Screen
from .stages import Actuator, Camera, Formatter, Llm, Perceiver, Rectifier, Retriever

SAME_BAD_REPLY_LIMIT = 3


@dataclass
class AgentSettings:
    max_steps: int = 10
    max_failures: int = 5
    use_image: bool = False
    feedback: bool = True
    keep_screens: bool = True


@dataclass
class Stages:
    """The built stages of one run, typed by their protocols (periguru.stages): any object with the
    stage's method fits, so a test can pass small fakes."""
    camera: Camera
    rectifier: Rectifier
    perception: Perceiver
    formatter: Formatter
    retriever: Retriever
    llm: Llm
    actuator: Actuator


@dataclass
class Agent:
    stages: Stages
    settings: AgentSettings = field(default_factory=AgentSettings)
    recorder: EpisodeRecorder | None = None
    on_step: Callable[[Step], None] | None = None

    def run(self, task: str, task_id: str = "", app: str = "", config: dict | None = None) -> Episode:
        episode = Episode(task=task, task_id=task_id, app=app, config=config or {})
        if self.recorder:
            self.recorder.start(episode)
        failures, bad_replies = 0, []
        try:
            for index in range(self.settings.max_steps):
                step, screen = self.step(episode, index)
                episode.steps.append(step)
                if self.recorder:
                    self.recorder.record(episode, step, screen)
                if self.on_step:
                    self.on_step(step)
                if isinstance(step.action, Finish):
                    return self._end(episode, "finished", "the assistant called Finish()")
                failures = 0 if step.outcome.ok else failures + 1
                bad_replies = [] if step.outcome.ok else bad_replies + [step.reply]
                if len(bad_replies) >= SAME_BAD_REPLY_LIMIT and len(set(bad_replies[-SAME_BAD_REPLY_LIMIT:])) == 1:
                    return self._end(episode, "failed", f"the same unusable reply {SAME_BAD_REPLY_LIMIT} "
                                                        f"times in a row: {step.outcome.feedback}")
                if failures >= self.settings.max_failures:
                    return self._end(episode, "failed", f"{failures} failed steps in a row; last: "
                                                        f"{step.outcome.feedback}")
            return self._end(episode, "step_limit", f"no Finish() within {self.settings.max_steps} steps")
        except KeyboardInterrupt:
            self._end(episode, "interrupted", "stopped by the user")
            raise
        except PeriguruError as error:
            return self._end(episode, "error", str(error))

    def _end(self, episode: Episode, result: str, reason: str) -> Episode:
        episode.result, episode.reason = result, reason
        if self.recorder:
            self.recorder.save(episode)
        return episode

    def step(self, episode: Episode, index: int) -> tuple[Step, Screen]:
        timings: dict[str, float] = {}

        def timed(name, call, *args):
            start = time.perf_counter()
            result = call(*args)
            timings[name] = (time.perf_counter() - start) * 1000
            return result

        s = self.stages
        frame = timed("camera", s.camera.capture)
        image = timed("rectifier", s.rectifier.rectify, frame)
        screen = timed("perception", s.perception.perceive, image)
        timings.update({f"perception.{k}": v for k, v in screen.timings.items()})
        parts = timed("formatter", s.formatter.render, screen, episode.steps)
        examples = timed("retriever", s.retriever.nearest, episode.task, episode.app)
        prompt = build_prompt(episode.task, screen, parts, episode.steps,
                              examples[0] if examples else None,
                              self.settings.use_image, self.settings.feedback)
        reply = timed("llm", s.llm.decide, prompt)
        action, outcome = None, None
        try:
            action = parse_action(reply.text)
        except ActionParseError as error:
            outcome = Outcome(False, f"your reply could not be used: {error}")
        if action is not None:
            outcome = self._act(action, screen, timings)
        step = Step(index=index, prompt=prompt.text, reply=reply.text, action=action, outcome=outcome,
                    timings=timings, usage=reply.usage,
                    screen=screen.to_dict() if self.settings.keep_screens else None)
        return step, screen

    def _act(self, action, screen: Screen, timings: dict) -> Outcome:
        resolve = getattr(self.stages.formatter, "resolve", None)
        try:
            concrete = resolve(action, screen) if resolve else action
        except PeriguruError as error:
            return Outcome(False, str(error))
        target = getattr(concrete, "target", None)
        if isinstance(concrete, (Tap, LongPress, Scroll)) and isinstance(target, int) \
                and screen.find(target) is None:
            ids = screen.ids()
            known = f"ids on this screen run from {min(ids)} to {max(ids)}" if ids else "the screen shows no elements"
            return Outcome(False, f"there is no element {target} on this screen ({known})")
        if isinstance(concrete, Finish):
            return Outcome(True, "finished")
        start = time.perf_counter()
        try:
            outcome = self.stages.actuator.perform(concrete, screen)
        except PeriguruError as error:
            outcome = Outcome(False, str(error))
        timings["actuator"] = (time.perf_counter() - start) * 1000
        if outcome.ok and not outcome.feedback:
            outcome.feedback = f"done: {format_action(concrete)}"
        return outcome
