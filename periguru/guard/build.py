"""The guard of one run, from its config: `guard:` (GuardSettings), the `confirmer` stage, and
`agent.dry_run` (the same as guard.mode=dry-run)."""

from __future__ import annotations

from typing import Any

from ..errors import PeriguruError
from ..plugins import get_registry
from ..session import Session
from .guard import ActionGuard
from .settings import MODES, GuardSettings


def guard_settings(cfg: Any) -> GuardSettings:
    values = dict(cfg.get("guard") or {})
    known = GuardSettings.__dataclass_fields__
    unknown = [k for k in values if k not in known]
    if unknown:
        raise PeriguruError(f"guard has no setting {', '.join(unknown)}; its settings: {', '.join(known)}")
    settings = GuardSettings(**{k: list(v) if k == "words" else v for k, v in values.items()})
    for key in ("mode", "simulated"):
        if getattr(settings, key) not in MODES:
            raise PeriguruError(f"guard.{key} must be one of {', '.join(MODES)}, not {getattr(settings, key)!r}")
    if (cfg.get("agent") or {}).get("dry_run"):
        settings.mode = settings.simulated = "dry-run"
    return settings


def build_guard(cfg: Any, session: Session, actuator: object) -> ActionGuard:
    """`actuator` decides which mode applies: a simulated one (class attribute `simulated = True`)
    gets guard.simulated, every other guard.mode."""
    settings = guard_settings(cfg)
    confirmer = get_registry().create("confirmer", cfg.get("confirmer") or {"name": "terminal"}, session)
    return ActionGuard(
        settings, confirmer.confirm, session.run_dir, simulated=bool(getattr(actuator, "simulated", False))
    )
