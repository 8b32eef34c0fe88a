"""The stage protocols: one method, one job each. A plugin is any class with that method.

A plugin's constructor takes its parameters as typed keyword arguments with defaults; the host
turns that signature into the typed config Hydra checks. A constructor that also names a
`session` parameter receives the running `Session` (the simulated phone, the task, the run folder).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from .actions import Action
from .elements import Element
from .episode import Outcome, Step, Usage
from .screen import Frame, Screen

STAGES = ("camera", "rectifier", "detector", "ocr", "icon_labeller", "clusterer", "sorter",
          "formatter", "retriever", "llm", "actuator")


@dataclass
class Example:
    """A solved task from the case database, as the retriever hands it to the prompt."""
    instruction: str
    app: str
    steps: list[str]
    score: float = 0.0


@dataclass
class PromptParts:
    """What a formatter makes of a screen: the text the LLM reads and, optionally, a picture."""
    screen_text: str
    image: np.ndarray | None = None
    legend: str = ""


@dataclass
class Prompt:
    """Everything a backend may use. Text backends read `system` + `text` (+ `image`); offline
    backends may also look at the structured `screen` the text was made from."""
    system: str
    text: str
    task: str
    screen: Screen
    image: np.ndarray | None = None
    history: list[Step] = field(default_factory=list)
    example: Example | None = None


@dataclass
class Reply:
    text: str
    usage: Usage = field(default_factory=Usage)
    backend: str = ""
    cached: bool = False


@runtime_checkable
class Camera(Protocol):
    def capture(self) -> Frame: ...


@runtime_checkable
class Rectifier(Protocol):
    def rectify(self, frame: Frame) -> np.ndarray: ...


@runtime_checkable
class Detector(Protocol):
    def detect(self, image: np.ndarray) -> list[Element]: ...


@runtime_checkable
class Ocr(Protocol):
    def read(self, image: np.ndarray) -> list[Element]: ...


@runtime_checkable
class IconLabeller(Protocol):
    def label(self, image: np.ndarray, elements: list[Element]) -> list[Element]: ...


@runtime_checkable
class Clusterer(Protocol):
    def group(self, elements: list[Element], size: tuple[int, int]) -> list[Element]: ...


@runtime_checkable
class Sorter(Protocol):
    def arrange(self, elements: list[Element], size: tuple[int, int]) -> tuple[list[Element], list[int]]: ...


@runtime_checkable
class Formatter(Protocol):
    def render(self, screen: Screen, history: list[Step]) -> PromptParts: ...


@runtime_checkable
class Retriever(Protocol):
    def nearest(self, task: str, app: str = "") -> list[Example]: ...


@runtime_checkable
class Llm(Protocol):
    def decide(self, prompt: Prompt) -> Reply: ...


@runtime_checkable
class Actuator(Protocol):
    def perform(self, action: Action, screen: Screen) -> Outcome: ...


PROTOCOLS = {
    "camera": Camera, "rectifier": Rectifier, "detector": Detector, "ocr": Ocr,
    "icon_labeller": IconLabeller, "clusterer": Clusterer, "sorter": Sorter,
    "formatter": Formatter, "retriever": Retriever, "llm": Llm, "actuator": Actuator,
}
