"""What happened: the outcome of one action, one step of the loop, one whole episode."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .actions import Action, action_from_dict, action_to_dict
from .geometry import Point

# Why an action failed or did nothing, for backends that read structure instead of prose.
REASONS = (
    "",  # nothing to report
    "unusable_reply",  # the reply held no action that could be parsed
    "no_element",  # the reply named an element id that is not on the screen
    "bad_target",  # a target that cannot be touched (a grid cell not resolved, a point off the screen)
    "nothing_changed",  # the touch landed but the screen stayed the same
    "touched_nothing",  # the touch landed on nothing that responds
    "no_keyboard",  # Text() with no soft keyboard on the screen
    "cannot_type",  # a character the keyboard has no key for, or the keyboard closed while typing
    "cannot_scroll",  # the swipe moved nothing
    "unreachable",  # the arm cannot reach the point (outside its workspace, IK failed)
    "missed",  # the arm's touch did not register on the glass (too light, off target)
    "calibration",  # no usable calibration for the rig
    "hardware",  # the rig or device failed
    "denied",  # the guard held back an action that may not be undone and the user did not allow it
    "error",  # any other stage error
)


@dataclass
class Outcome:
    """What the actuator reports. `feedback` goes into the history the LLM reads next; `changed`
    (did the screen change, None when unknown) and `reason` (one of REASONS) say the same for code."""

    ok: bool
    feedback: str = ""
    point: Point | None = None
    end_point: Point | None = None
    changed: bool | None = None
    reason: str = ""

    def __post_init__(self) -> None:
        if self.reason not in REASONS:
            raise ValueError(f"unknown outcome reason {self.reason!r}; known: {', '.join(r for r in REASONS if r)}")

    def to_dict(self) -> dict[str, Any]:
        data: dict[str, Any] = {"ok": self.ok, "feedback": self.feedback}
        if self.point is not None:
            data["point"] = self.point.to_list()
        if self.end_point is not None:
            data["end_point"] = self.end_point.to_list()
        if self.changed is not None:
            data["changed"] = self.changed
        if self.reason:
            data["reason"] = self.reason
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Outcome:
        return cls(
            ok=bool(data["ok"]),
            feedback=data.get("feedback", ""),
            point=Point.from_list(data["point"]) if data.get("point") else None,
            end_point=Point.from_list(data["end_point"]) if data.get("end_point") else None,
            changed=data.get("changed"),
            reason=data.get("reason", ""),
        )


@dataclass
class Usage:
    prompt_tokens: int = 0
    completion_tokens: int = 0
    cost: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {"prompt_tokens": self.prompt_tokens, "completion_tokens": self.completion_tokens, "cost": self.cost}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Usage:
        return cls(
            int(data.get("prompt_tokens", 0)), int(data.get("completion_tokens", 0)), float(data.get("cost", 0.0))
        )


@dataclass
class Step:
    index: int
    prompt: str
    reply: str
    action: Action | None
    outcome: Outcome
    timings: dict[str, float] = field(default_factory=dict)
    usage: Usage = field(default_factory=Usage)
    screenshot: str = ""
    screen: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "index": self.index,
            "prompt": self.prompt,
            "reply": self.reply,
            "action": action_to_dict(self.action) if self.action is not None else None,
            "outcome": self.outcome.to_dict(),
            "timings": dict(self.timings),
            "usage": self.usage.to_dict(),
            "screenshot": self.screenshot,
            "screen": self.screen,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Step:
        return cls(
            index=int(data["index"]),
            prompt=data["prompt"],
            reply=data["reply"],
            action=action_from_dict(data["action"]) if data.get("action") else None,
            outcome=Outcome.from_dict(data["outcome"]),
            timings={k: float(v) for k, v in data.get("timings", {}).items()},
            usage=Usage.from_dict(data.get("usage", {})),
            screenshot=data.get("screenshot", ""),
            screen=data.get("screen"),
        )


@dataclass
class Episode:
    task: str
    task_id: str = ""
    app: str = ""
    steps: list[Step] = field(default_factory=list)
    result: str = "running"
    reason: str = ""
    success: bool | None = None
    config: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {
            "task": self.task,
            "task_id": self.task_id,
            "app": self.app,
            "steps": [s.to_dict() for s in self.steps],
            "result": self.result,
            "reason": self.reason,
            "success": self.success,
            "config": self.config,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Episode:
        return cls(
            task=data["task"],
            task_id=data.get("task_id", ""),
            app=data.get("app", ""),
            steps=[Step.from_dict(s) for s in data.get("steps", [])],
            result=data.get("result", "running"),
            reason=data.get("reason", ""),
            success=data.get("success"),
            config=data.get("config", {}),
        )
