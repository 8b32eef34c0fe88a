"""`ActionGuard`: the agent asks it before every action; it answers None (go ahead) or the Outcome
that stands in for the action (denied, or shown and not done in a dry run). Each risky action and
what became of it is one line of `guard.jsonl` in the run folder."""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from pathlib import Path

from ..actions import Action, format_action
from ..episode import Outcome
from ..screen import Screen
from .request import ConfirmRequest
from .risk import risk_of, screen_text
from .settings import MODES, GuardSettings

GUARD_LOG = "guard.jsonl"


class ActionGuard:
    def __init__(
        self,
        settings: GuardSettings,
        confirm: Callable[[ConfirmRequest], bool],
        log_dir: Path | None = None,
        simulated: bool = False,
    ):
        self.mode = settings.simulated if simulated else settings.mode
        if self.mode not in MODES:
            raise ValueError(f"guard mode {self.mode!r} is not one of {', '.join(MODES)}")
        self.words = list(settings.words)
        self.confirm = confirm
        self.log_path = Path(log_dir) / GUARD_LOG if log_dir is not None else None
        self.counts: dict[str, int] = {}

    def review(self, action: Action, screen: Screen, task: str) -> Outcome | None:
        why, target = risk_of(action, screen, task, self.words)
        call = format_action(action)
        if self.mode == "dry-run":
            if why:
                self._log(call, why, target, "would_ask")
            note = f" (it would ask you first: {why})" if why else ""
            return Outcome(True, f"dry run: {call} was shown, not done{note}; nothing was touched", reason="")
        if not why:
            return None
        if self.mode == "allow":
            self._log(call, why, target, "would_ask")
            return None
        if self.mode == "ask":
            request = ConfirmRequest(call, why, task, target, screen_text(screen)[:2000])
            if self.confirm(request):
                self._log(call, why, target, "confirmed")
                return None
        self._log(call, why, target, "denied")
        by = "the user did not allow it" if self.mode == "ask" else "guard.mode=deny refuses it"
        return Outcome(
            False,
            f"{call} was not done: {why}, and {by}. Do not try it again: find another way or Finish()",
            changed=False,
            reason="denied",
        )

    def _log(self, call: str, why: str, target: str, decision: str) -> None:
        self.counts[decision] = self.counts.get(decision, 0) + 1
        if self.log_path is None:
            return
        line = json.dumps({"action": call, "why": why, "target": target, "mode": self.mode, "decision": decision})
        with self.log_path.open("a") as handle:
            handle.write(line + "\n")
            handle.flush()
            os.fsync(handle.fileno())


def dry_run_guard() -> ActionGuard:
    """The guard of `agent.dry_run=true` where no guard was configured: shows each action, touches nothing."""
    return ActionGuard(GuardSettings(mode="dry-run", simulated="dry-run"), lambda request: False)


def count_decisions(folder: Path, decision: str = "would_ask") -> int:
    """How many `decision` lines the guard logs under `folder` hold (e.g. a benchmark's run)."""
    total = 0
    for log in Path(folder).rglob(GUARD_LOG):
        total += sum(json.loads(line).get("decision") == decision for line in log.read_text().splitlines() if line)
    return total
