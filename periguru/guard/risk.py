"""Which actions may not be undone. A touch is risky when

- what it touches says a risky word ("Pay now", "Send", an icon labelled "delete") in a few words, as
  a button does (a headline that says "call" is not a button), or
- it is a short confirmation ("OK", "Yes", "Confirm", ...) on a screen that says a risky word
  ("Delete 3 photos?"), or
- the task says a risky word and what it touches has no name to judge by (an unnamed icon, a point).

Scrolling, going back, typing and finishing are never risky.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from ..actions import Action, LongPress, Tap
from ..elements import Element
from ..geometry import Point
from ..screen import Screen

RISKY_WORDS = (
    "pay",
    "buy",
    "order",
    "send",
    "post",
    "delete",
    "call",
    "transfer",
    "uninstall",
    "sign out",
    "purchase",
    "checkout",
    "check out",
    "log out",
    "remove",
    "erase",
    "reset",
)
CONFIRMING_WORDS = ("ok", "yes", "confirm", "continue", "agree", "allow", "accept", "done", "submit", "proceed")
BUTTON_WORDS = 5  # what says more is a headline or a message, not a button ("Police call for witnesses")
COUNT = re.compile(r"^\s*[\d.,]+[kKmM]?\s+\w+\s*$")  # "0 posts", "1.2k orders": a number shown, not a button
CONFIRM_WORDS = 3  # "OK", "Yes, delete", "Confirm order"
SUFFIXES = r"(?:s|es|ed|d|ing|ment|ments)?"


def _pattern(words: Iterable[str]) -> re.Pattern[str]:
    alternatives = "|".join(re.escape(w.strip().lower()).replace(r"\ ", r"\s+") for w in words if w.strip())
    return re.compile(rf"\b(?:{alternatives}){SUFFIXES}\b", re.IGNORECASE) if alternatives else re.compile(r"(?!x)x")


def risky_word(text: str, words: Iterable[str]) -> str:
    """The first risky word in `text` (as written there), or ""."""
    found = _pattern(words).search(text or "")
    return found.group(0) if found else ""


def element_text(element: Element) -> str:
    parts = [element.text or "", element.label or ""]
    parts += [element_text(child) for child in element.children]
    return " ".join(p for p in parts if p).strip()


def touched_element(action: Action, screen: Screen) -> Element | None:
    target = action.target if isinstance(action, (Tap, LongPress)) else None
    if isinstance(target, int) and not isinstance(target, bool):
        return next((e for e in screen.walk() if e.id == target), None)
    if isinstance(target, Point):
        under = [e for e in screen.walk() if e.box.contains(target)]
        return min(under, key=lambda e: e.box.area) if under else None
    return None


def screen_text(screen: Screen) -> str:
    return " ".join(e.text for e in screen.walk() if e.text)


def risk_of(action: Action, screen: Screen, task: str, words: Iterable[str]) -> tuple[str, str]:
    """(why the action may not be undone, the text of what it touches); why is "" when it is safe."""
    if not isinstance(action, (Tap, LongPress)):
        return "", ""
    words = list(words)
    element = touched_element(action, screen)
    target = element_text(element) if element is not None else ""
    length = len(target.split())
    if length <= BUTTON_WORDS and not COUNT.match(target) and (word := risky_word(target, words)):
        return f"it touches {target!r}, which says {word!r}", target
    confirms = 0 < length <= CONFIRM_WORDS and risky_word(target.split()[0], CONFIRMING_WORDS)
    if confirms and (word := risky_word(screen_text(screen), words)):
        return f"it confirms on a screen that says {word!r}", target
    if not target and (word := risky_word(task, words)):
        return f"the task says {word!r} and what it touches has no name to judge by", target
    return "", target
