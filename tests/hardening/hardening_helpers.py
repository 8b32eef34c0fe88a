"""Helpers of the bad-input corpus (tests/hardening): every input is handled (a clear error, feedback, or a named bound) within
a generous time limit. The limit is a hang detector, not a speed test."""

from __future__ import annotations

import signal
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

from periguru.elements import Element
from periguru.episode import Outcome
from periguru.geometry import Box
from periguru.screen import Frame, Screen
from periguru.stages import PromptParts, Reply
from periguru.targets import ElementTargets

HANG_LIMIT_S = 10


class Hung(Exception):
    pass


@contextmanager
def time_limit(seconds: float = HANG_LIMIT_S):
    """Raise Hung when the block runs longer than `seconds` (SIGALRM: the main thread only)."""

    def on_alarm(signum, frame):
        raise Hung(f"still running after {seconds} s: a hang or unbounded work")

    previous = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def screen() -> Screen:
    return Screen(
        image=np.zeros((2340, 1080, 3), np.uint8),
        width=1080,
        height=2340,
        elements=[Element(1, "Button", Box(0, 0, 1080, 200), text="Menu")],
        order=[1],
    )


@dataclass
class ScriptedLlmFake:
    replies: list[str]
    turn: int = 0

    def decide(self, prompt) -> Reply:
        self.turn += 1
        return Reply(self.replies[min(self.turn, len(self.replies)) - 1], backend="fake")


@dataclass
class RecordingActuatorFake:
    performed: list = field(default_factory=list)

    def perform(self, action, screen) -> Outcome:
        self.performed.append(action)
        return Outcome(True, "", changed=True)


class Still:
    def capture(self):
        return Frame(np.zeros((2340, 1080, 3), np.uint8), source="fake")

    def rectify(self, frame):
        return frame.image

    def perceive(self, image):
        return screen()

    def render(self, screen, history):
        return PromptParts(screen_text="1 Menu", targets=ElementTargets())

    def nearest(self, task, app=""):
        return []
