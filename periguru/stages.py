"""The stage protocols: one method, one job each. A plugin is any class with that method.

`STAGE_TABLE` at the end is the one list of stages: the config keys, the protocols, the hooks
(`periguru.hookspecs` makes one `register_<stage>s` hook per row) and the plugin listing all come
from it.

A plugin's constructor takes its parameters as typed keyword arguments with defaults; the host
turns that signature into the typed config Hydra checks. A constructor that also names a
`session` parameter receives the running `Session` (the simulated phone, the task, the run folder).
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from .actions import Action
from .elements import Element
from .episode import Outcome, Step, Usage
from .guard.request import ConfirmRequest
from .screen import Frame, Screen
from .targets import ElementTargets, Targets


@dataclass
class Example:
    """A solved task from the case database, as the retriever hands it to the prompt."""

    instruction: str
    app: str
    steps: list[str]
    score: float = 0.0


@dataclass
class PromptParts:
    """What a formatter makes of a screen: the text the LLM reads, optionally a picture, and what
    the ids in a reply address (`targets`: the screen's elements unless the formatter says else)."""

    screen_text: str
    image: np.ndarray | None = None
    legend: str = ""
    targets: Targets = field(default_factory=ElementTargets)


@dataclass
class Prompt:
    """Everything a backend may use. Text backends read `system` + `text` (+ `image`); offline
    backends read the structure the text was made from: the `screen`, the `targets` its ids address,
    the `history`, and `screens`, the perceived screen each step of the history was decided on
    (always there, whatever the recording settings; see `screen_before`)."""

    system: str
    text: str
    task: str
    screen: Screen
    image: np.ndarray | None = None
    history: list[Step] = field(default_factory=list)
    example: Example | None = None
    targets: Targets = field(default_factory=ElementTargets)
    screens: list[Screen] = field(default_factory=list)

    def screen_before(self, step: Step) -> Screen | None:
        """The screen that `step` of the history was decided on, when the prompt carries it."""
        return self.screens[step.index] if 0 <= step.index < len(self.screens) else None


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
    """Nest the elements and order every parent's children: the returned roots, walked depth
    first, are the reading order (the pipeline numbers the ids in that walk)."""

    def arrange(self, elements: list[Element], size: tuple[int, int]) -> list[Element]: ...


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
class StatefulLlm(Protocol):
    """Optional beside `decide`, for a backend that remembers its own decisions between steps: the
    agent calls `start(task)` before an episode's first step, so that nothing carries over from the
    episode before. Such a backend keys what it remembers by the step it decided (the history's
    `index`), never by what a recording setting keeps."""

    def start(self, task: str) -> None: ...


@runtime_checkable
class Actuator(Protocol):
    def perform(self, action: Action, screen: Screen) -> Outcome: ...


@runtime_checkable
class Confirmer(Protocol):
    """Says yes or no to an action that may not be undone (pay, send, delete, ...), which the guard
    (`periguru.guard`) holds back until then: at a terminal, by voice, in a GUI."""

    def confirm(self, request: ConfirmRequest) -> bool: ...


@runtime_checkable
class Perceiver(Protocol):
    """What the agent needs of perception: a structured screen from a picture. Not a stage of its
    own: `periguru.perception.pipeline.Perception` chains the five perception stages into one."""

    def perceive(self, image: np.ndarray) -> Screen: ...


@dataclass(frozen=True)
class StageSpec:
    """One stage: its config key, its protocol, the one method a plugin of it must have, what its
    plugins are called in prose, and the part of the loop it belongs to (observe, perceive, decide,
    act). Its hook is `register_<name>s`."""

    name: str
    protocol: type
    method: str
    what: str
    part: str

    @property
    def hook(self) -> str:
        return f"register_{self.name}s"

    @property
    def call(self) -> str:
        """The method as a plugin writes it, from the protocol: `detect(image: np.ndarray) -> list[Element]`."""
        signature = inspect.signature(getattr(self.protocol, self.method))
        params = [
            f"{p.name}: {p.annotation}" + ("" if p.default is p.empty else f" = {p.default!r}")
            for p in signature.parameters.values()
            if p.name != "self"
        ]
        return f"{self.method}({', '.join(params)}) -> {signature.return_annotation}"

    @property
    def hook_doc(self) -> str:
        return f"Register {self.what} classes, each with `{self.call}`: call `register(name, cls)`."


STAGE_TABLE: tuple[StageSpec, ...] = (
    StageSpec("camera", Camera, "capture", "camera", "observe"),
    StageSpec("rectifier", Rectifier, "rectify", "rectifier", "observe"),
    StageSpec("detector", Detector, "detect", "widget detector", "perceive"),
    StageSpec("ocr", Ocr, "read", "OCR", "perceive"),
    StageSpec("icon_labeller", IconLabeller, "label", "icon labeller", "perceive"),
    StageSpec("clusterer", Clusterer, "group", "list clusterer", "perceive"),
    StageSpec("sorter", Sorter, "arrange", "reading-order sorter", "perceive"),
    StageSpec("formatter", Formatter, "render", "prompt formatter", "decide"),
    StageSpec("retriever", Retriever, "nearest", "example retriever", "decide"),
    StageSpec("llm", Llm, "decide", "LLM backend", "decide"),
    StageSpec("actuator", Actuator, "perform", "actuator", "act"),
    StageSpec("confirmer", Confirmer, "confirm", "action confirmer", "act"),
)

STAGES: tuple[str, ...] = tuple(stage.name for stage in STAGE_TABLE)
PROTOCOLS: dict[str, type] = {stage.name: stage.protocol for stage in STAGE_TABLE}
STAGE_OF: dict[str, StageSpec] = {stage.name: stage for stage in STAGE_TABLE}
PERCEPTION_STAGES: tuple[str, ...] = tuple(stage.name for stage in STAGE_TABLE if stage.part == "perceive")
"""The stages `periguru.perception.pipeline.Perception` takes, in its constructor's order."""
