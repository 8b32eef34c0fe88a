"""One line per finished task and route, appended and flushed as soon as the task ends."""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path

from ..privacy.secrets import scrub_data

RESULTS_FILE = "results.jsonl"


@dataclass
class TaskResult:
    task_id: str
    suite: str
    kind: str
    app: str
    success: bool
    steps: int
    optimal_steps: int
    result: str
    reason: str = ""
    wall_s: float = 0.0
    stage_ms: dict[str, float] = field(default_factory=dict)
    prompt_tokens: int = 0
    completion_tokens: int = 0
    cost: float = 0.0
    episode_dir: str = ""
    route: str = "plan"  # "execution" through a rig, "plan" in software (periguru.bench.routes)

    @classmethod
    def from_dict(cls, data: dict) -> TaskResult:
        known = cls.__dataclass_fields__
        return cls(**{k: v for k, v in data.items() if k in known})


def load_results(folder: Path) -> list[TaskResult]:
    path = Path(folder) / RESULTS_FILE
    if not path.exists():
        return []
    results = []
    for line in path.read_text().splitlines():
        if not line.strip():
            continue
        try:
            results.append(TaskResult.from_dict(json.loads(line)))
        except (json.JSONDecodeError, TypeError):
            continue  # a line cut short by a crash: that task runs again
    return results


def append_result(folder: Path, result: TaskResult) -> None:
    with (Path(folder) / RESULTS_FILE).open("a") as handle:
        handle.write(json.dumps(scrub_data(asdict(result))) + "\n")  # no API key is ever written
        handle.flush()
        os.fsync(handle.fileno())
