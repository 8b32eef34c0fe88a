"""What a running episode shares with the stages that ask for it (a `session` parameter)."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass
class Session:
    """`phone` is the simulated phone (None on real hardware); `task` the task being run, with
    its reference solution, which only evaluation-only stages such as the oracle may read."""
    run_dir: Path
    phone: Any = None
    task: Any = None
    seed: int = 0
    extras: dict = field(default_factory=dict)
