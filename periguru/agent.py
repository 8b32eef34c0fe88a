"""The loop: observe → perceive → prompt → decide → parse → act → record the outcome."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any, TypeVar

from .actions import Action, ActionParseError, Finish, format_action, parse_action
from .episode import Episode, Outcome, Step
from .errors import ActionError, HardwareError, PeriguruError
from .guard.guard import ActionGuard, dry_run_guard
from .interrupts import deferred
from .prompt import build_prompt
from .recorder import EpisodeRecorder
from .screen import Frame, Screen
from .stages import Actuator, Camera, Example, Formatter, Llm, Perceiver, Rectifier, Retriever, StatefulLlm
from .targets import Targets

Result = TypeVar("Result")

SAME_BAD_REPLY_LIMIT = 3


@dataclass
class AgentSettings:
    max_steps: int = 10
    max_failures: int = 5
    use_image: bool = False
    feedback: bool = True
    keep_screens: bool = True  # write each step's perceived screen into the record (never read by the loop)
    video: bool = False  # write episode.mp4: the camera view with each action drawn
    dry_run: bool = False  # plan and show each action, never touch (the same as guard.mode=dry-run)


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
class EpisodeMemory:
    """What the agent keeps while it runs one episode: the retriever's example (asked once, at the
    first step) and the perceived screen each step was decided on (for backends, through
    `Prompt.screens`; kept whatever `keep_screens` says, without their pictures)."""

    examples: list[Example] | None = None
    screens: list[Screen] = field(default_factory=list)


@dataclass
class Agent:
    stages: Stages
    settings: AgentSettings = field(default_factory=AgentSettings)
    recorder: EpisodeRecorder | None = None
    on_step: Callable[[Step], None] | None = None
    guard: ActionGuard | None = None  # asks before an action that may not be undone (periguru.guard)
    memory: EpisodeMemory = field(default_factory=EpisodeMemory, repr=False)

    def run(self, task: str, task_id: str = "", app: str = "", config: dict[str, Any] | None = None) -> Episode:
        episode = Episode(task=task, task_id=task_id, app=app, config=config or {})
        self.memory = EpisodeMemory()
        if self.recorder:
            self.recorder.start(episode)
        failures = 0
        bad_replies: list[str] = []
        try:
            if isinstance(self.stages.llm, StatefulLlm):
                self.stages.llm.start(task)
            for index in range(self.settings.max_steps):
                step, screen, frame = self.step(episode, index)
                with deferred():  # a signal here waits: episode.json and steps.jsonl list the same steps
                    episode.steps.append(step)
                    if self.recorder:
                        self.recorder.record(episode, step, screen, frame)
                if self.on_step:
                    self.on_step(step)
                if isinstance(step.action, Finish):
                    return self._end(episode, "finished", "the assistant called Finish()")
                failures = 0 if step.outcome.ok else failures + 1
                bad_replies = [] if step.outcome.ok else bad_replies + [step.reply]
                if len(bad_replies) >= SAME_BAD_REPLY_LIMIT and len(set(bad_replies[-SAME_BAD_REPLY_LIMIT:])) == 1:
                    return self._end(
                        episode,
                        "failed",
                        f"the same unusable reply {SAME_BAD_REPLY_LIMIT} times in a row: {step.outcome.feedback}",
                    )
                if failures >= self.settings.max_failures:
                    return self._end(
                        episode, "failed", f"{failures} failed steps in a row; last: {step.outcome.feedback}"
                    )
            return self._end(episode, "step_limit", f"no Finish() within {self.settings.max_steps} steps")
        except KeyboardInterrupt as interrupt:
            self._end(episode, "interrupted", str(interrupt) or "stopped by the user")
            raise
        except PeriguruError as error:
            return self._end(episode, "error", str(error))
        except Exception as error:  # a bug: the record says so before the traceback is shown
            self._end(episode, "error", f"{type(error).__name__}: {error}")
            raise

    def _end(self, episode: Episode, result: str, reason: str) -> Episode:
        episode.result, episode.reason = result, reason
        if self.recorder:
            with deferred():
                self.recorder.save(episode)
        return episode

    def step(self, episode: Episode, index: int) -> tuple[Step, Screen, Frame]:
        """One turn of the loop: the step as recorded, the screen it was decided on, the camera's frame."""
        timings: dict[str, float] = {}

        def timed(name: str, call: Callable[..., Result], *args: Any) -> Result:
            start = time.perf_counter()
            try:
                return call(*args)
            finally:  # a stage that fails (or a reply that does not parse) is timed too
                timings[name] = (time.perf_counter() - start) * 1000

        s = self.stages
        frame = timed("camera", s.camera.capture)
        image = timed("rectifier", s.rectifier.rectify, frame)
        screen = timed("perception", s.perception.perceive, image)
        timings.update({f"perception.{k}": v for k, v in screen.timings.items()})
        parts = timed("formatter", s.formatter.render, screen, episode.steps)
        if self.memory.examples is None:  # the same question every step: asked once per episode
            self.memory.examples = timed("retriever", s.retriever.nearest, episode.task, episode.app)
        examples = self.memory.examples
        prompt = build_prompt(
            episode.task,
            screen,
            parts,
            episode.steps,
            examples[0] if examples else None,
            self.settings.use_image,
            self.settings.feedback,
            self.memory.screens,
        )
        reply = timed("llm", s.llm.decide, prompt)
        action: Action | None = None
        try:
            action = timed("parse", parse_action, reply.text)
        except ActionParseError as error:
            outcome = Outcome(False, f"your reply could not be used: {error}", reason=error.reason)
        else:
            outcome = self._act(action, prompt.targets, screen, timings, prompt.task)
        self.memory.screens.append(replace(screen, image=None))
        step = Step(
            index=index,
            prompt=prompt.text,
            reply=reply.text,
            action=action,
            outcome=outcome,
            timings=timings,
            usage=reply.usage,
            screen=screen.to_dict() if self.settings.keep_screens else None,
        )
        return step, screen, frame

    def _act(
        self, action: Action, targets: Targets, screen: Screen, timings: dict[str, float], task: str = ""
    ) -> Outcome:
        """Resolve the reply's target (grid cells become points; an element id must be on the
        screen), then let the actuator perform it. Every failure says why in `Outcome.reason`."""
        try:
            concrete = targets.resolve(action, screen)
        except ActionError as error:
            return Outcome(False, str(error), reason=error.reason)
        except PeriguruError as error:
            return Outcome(False, str(error), reason="error")
        if isinstance(concrete, Finish):
            return Outcome(True, "finished")
        if self.settings.dry_run and self.guard is None:  # never touch, even with no guard configured
            self.guard = dry_run_guard()
        if self.guard is not None and (held := self.guard.review(concrete, screen, task)) is not None:
            return held
        start = time.perf_counter()
        try:
            outcome = self.stages.actuator.perform(concrete, screen)
        except ActionError as error:
            outcome = Outcome(False, str(error), reason=error.reason)
        except HardwareError:
            raise  # a phone, camera or arm that is gone ends the episode (saved; its message says what to check)
        except PeriguruError as error:
            outcome = Outcome(False, str(error), reason="error")
        timings["actuator"] = (time.perf_counter() - start) * 1000
        if outcome.ok and not outcome.feedback:
            outcome.feedback = f"done: {format_action(concrete)}"
        return outcome
