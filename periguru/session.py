"""What a running episode shares with the stages that ask for it (a `session` parameter)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass
class Session:
    """`phone` is the simulated phone (None on real hardware); `task` the task being run, with
    its reference solution, which only evaluation-only stages such as the oracle may read.
    `rig` is the config's `rig:` section (the camera-and-arm rig's own parameters, empty without one)."""

    run_dir: Path
    phone: Any = None
    task: Any = None
    seed: int = 0
    extras: dict = field(default_factory=dict)
    rig: dict = field(default_factory=dict)

    def shared(self, key: str, factory: Callable[[], Any]) -> Any:
        """One object several stages share (the rig the camera and the actuator both drive), made by
        `factory` the first time any of them asks."""
        if key not in self.extras:
            self.extras[key] = factory()
        return self.extras[key]

    def close(self) -> None:
        """Close the shared objects that can be closed (renderers, hardware), newest first."""
        for value in reversed(list(self.extras.values())):
            close = getattr(value, "close", None)
            if callable(close):
                close()
