"""What a confirmer is asked: the action, why it may not be undone, and what the user would see."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ConfirmRequest:
    action: str  # the action as the assistant wrote it, e.g. Tap(12)
    why: str  # e.g. "the button says 'Pay now'"
    task: str  # the user's instruction
    target: str = ""  # the text of what would be touched
    screen_text: str = ""  # the screen's text, for a front-end that reads it aloud

    @property
    def question(self) -> str:
        what = f" on {self.target!r}" if self.target else ""
        return f"The assistant wants to do {self.action}{what}: {self.why}. This may not be undone. Allow it?"
