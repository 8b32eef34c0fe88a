"""What happened: the outcome of one action, one step of the loop, one whole episode."""
from __future__ import annotations

from dataclasses import dataclass, field

from .actions import Action, action_from_dict, action_to_dict
from .geometry import Point


@dataclass
class Outcome:
    """What the actuator reports. `feedback` goes into the history the LLM reads next."""
    ok: bool
    feedback: str = ""
    point: Point | None = None
    end_point: Point | None = None

    def to_dict(self) -> dict:
        data = {"ok": self.ok, "feedback": self.feedback}
        if self.point is not None:
            data["point"] = self.point.to_list()
        if self.end_point is not None:
            data["end_point"] = self.end_point.to_list()
        return data

    @classmethod
    def from_dict(cls, data: dict) -> "Outcome":
        return cls(ok=bool(data["ok"]), feedback=data.get("feedback", ""),
                   point=Point.from_list(data["point"]) if data.get("point") else None,
                   end_point=Point.from_list(data["end_point"]) if data.get("end_point") else None)


@dataclass
class Usage:
    prompt_tokens: int = 0
    completion_tokens: int = 0
    cost: float = 0.0

    def to_dict(self) -> dict:
        return {"prompt_tokens": self.prompt_tokens, "completion_tokens": self.completion_tokens,
                "cost": self.cost}

    @classmethod
    def from_dict(cls, data: dict) -> "Usage":
        return cls(int(data.get("prompt_tokens", 0)), int(data.get("completion_tokens", 0)),
                   float(data.get("cost", 0.0)))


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
    screen: dict | None = None

    def to_dict(self) -> dict:
        return {"index": self.index, "prompt": self.prompt, "reply": self.reply,
                "action": action_to_dict(self.action) if self.action is not None else None,
                "outcome": self.outcome.to_dict(), "timings": dict(self.timings),
                "usage": self.usage.to_dict(), "screenshot": self.screenshot, "screen": self.screen}

    @classmethod
    def from_dict(cls, data: dict) -> "Step":
        return cls(index=int(data["index"]), prompt=data["prompt"], reply=data["reply"],
                   action=action_from_dict(data["action"]) if data.get("action") else None,
                   outcome=Outcome.from_dict(data["outcome"]),
                   timings={k: float(v) for k, v in data.get("timings", {}).items()},
                   usage=Usage.from_dict(data.get("usage", {})),
                   screenshot=data.get("screenshot", ""), screen=data.get("screen"))


@dataclass
class Episode:
    task: str
    task_id: str = ""
    app: str = ""
    steps: list[Step] = field(default_factory=list)
    result: str = "running"
    reason: str = ""
    success: bool | None = None
    config: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"task": self.task, "task_id": self.task_id, "app": self.app,
                "steps": [s.to_dict() for s in self.steps], "result": self.result,
                "reason": self.reason, "success": self.success, "config": self.config}

    @classmethod
    def from_dict(cls, data: dict) -> "Episode":
        return cls(task=data["task"], task_id=data.get("task_id", ""), app=data.get("app", ""),
                   steps=[Step.from_dict(s) for s in data.get("steps", [])],
                   result=data.get("result", "running"), reason=data.get("reason", ""),
                   success=data.get("success"), config=data.get("config", {}))
