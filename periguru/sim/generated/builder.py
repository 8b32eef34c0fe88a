"""What a generated screen is built into: widgets (plain app-spec dicts), state, data, pop-ups, and
the tasks one could ask about them (`Candidate`s)."""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from . import content as C


@dataclass
class Candidate:
    """A task one could ask on this screen. `reveal`, if set, is a selector the task maker scrolls
    into view (down the body) before the steps, so the reference solution scrolls explicitly."""

    kind: str
    instruction: str
    success: str
    solution: list
    tags: list
    reveal: dict | None = None


@dataclass
class ScreenBuilder:
    rng: random.Random
    state: dict = field(default_factory=lambda: {"last": "", "opened": None, "selected": None})
    data: dict = field(default_factory=dict)
    modals: dict = field(default_factory=dict)
    candidates: list = field(default_factory=list)
    body: list = field(default_factory=list)
    used: set = field(default_factory=set)
    counter: int = 0
    titles: list = field(default_factory=list)  # screen titles that suit the first content section

    def suggest_titles(self, *titles: str) -> None:
        if not self.titles:
            self.titles = list(titles)

    def name(self, stem: str) -> str:
        self.counter += 1
        return f"{stem}{self.counter}"

    def pick(self, pool, k: int = 1):
        """k distinct values from pool that this screen does not show yet (by their first text)."""
        fresh = [p for p in pool if _key(p) not in self.used] or list(pool)
        chosen = self.rng.sample(fresh, min(k, len(fresh)))
        self.used.update(_key(p) for p in chosen)
        return chosen

    def add(self, *candidates: Candidate) -> None:
        self.candidates.extend(candidates)

    def action(self, value: str) -> list:
        return [{"set": {"last": repr(value)}}]


def _key(value) -> str:
    return str(value[0] if isinstance(value, tuple) else value).lower()


def person(b: ScreenBuilder) -> str:
    return f"{b.rng.choice(C.FIRST)} {b.rng.choice(C.LAST)}"


def people(b: ScreenBuilder, n: int) -> list[str]:
    names: list[str] = []
    while len(names) < n:
        name = person(b)
        if name not in names:
            names.append(name)
    return names
