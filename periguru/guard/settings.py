"""The config's `guard:` block."""

from __future__ import annotations

from dataclasses import dataclass, field

from .risk import RISKY_WORDS

MODES = ("ask", "deny", "allow", "dry-run")


@dataclass
class GuardSettings:
    mode: str = "ask"  # ask (the confirmer decides) | deny | allow (count only) | dry-run (touch nothing)
    simulated: str = "allow"  # the mode on a simulated phone, where nothing is real (ask to try the guard there)
    words: list[str] = field(default_factory=lambda: list(RISKY_WORDS))  # what makes an action risky
