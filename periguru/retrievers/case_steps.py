"""The step language of the case database: what a person would write down, by what the element
says rather than by an id that exists only on one screen.

    Tap "Settings"     Long_press "Photo 3"     Type "hello"     Scroll down     Back     Finish
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..actions import DIRECTIONS
from ..errors import PeriguruError

VERBS = ("Tap", "Long_press", "Type", "Scroll", "Back", "Finish")
_STEP = re.compile(r'^\s*(tap|long_press|type|scroll|back|finish)\b\s*(?:"(.*)"|(\w+))?\s*$', re.IGNORECASE)


@dataclass(frozen=True)
class CaseStep:
    verb: str
    argument: str = ""

    def __str__(self) -> str:
        if self.verb in ("Tap", "Long_press", "Type"):
            return f'{self.verb} "{self.argument}"'
        if self.verb == "Scroll":
            return f"Scroll {self.argument}"
        return self.verb


def parse_case_step(text: str) -> CaseStep:
    match = _STEP.match(text or "")
    if not match:
        raise PeriguruError(
            f"case step {text!r} is not one of: "
            + ", ".join(
                ['Tap "LABEL"', 'Long_press "LABEL"', 'Type "TEXT"', "Scroll up|down|left|right", "Back", "Finish"]
            )
        )
    verb = next(v for v in VERBS if v.lower() == match.group(1).lower())
    argument = match.group(2) if match.group(2) is not None else (match.group(3) or "")
    if verb in ("Tap", "Long_press", "Type") and match.group(2) is None:
        raise PeriguruError(f'case step {text!r}: {verb} needs its label in double quotes, e.g. {verb} "Settings"')
    if verb == "Scroll" and argument.lower() not in DIRECTIONS:
        raise PeriguruError(f"case step {text!r}: scroll up, down, left or right")
    if verb in ("Back", "Finish") and argument:
        raise PeriguruError(f"case step {text!r}: {verb} takes nothing")
    return CaseStep(verb, argument.lower() if verb == "Scroll" else argument)
