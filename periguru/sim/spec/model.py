"""The loaded form of an app spec (docs/app-spec.md): screens, widgets, modals, effects.

Props are kept as dicts of compiled values (`Template`, `Expr`, `Const`, effect lists), read by the
layout code; `loader` builds and checks them.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Any


@dataclass
class Const:
    """A literal value from the YAML; evaluating it gives a fresh copy."""

    value: Any

    def evaluate(self, namespace: dict):
        return copy.deepcopy(self.value)

    def render(self, namespace: dict):
        return self.evaluate(namespace)


@dataclass
class Effect:
    kind: str
    args: Any = None
    file: str = ""
    line: int = 0


@dataclass
class Widget:
    type: str
    props: dict
    key: str
    file: str = ""
    line: int = 0
    children: list[Widget] = field(default_factory=list)

    def get(self, name: str, default=None):
        return self.props.get(name, default)


@dataclass
class Screen:
    name: str
    props: dict
    body: list[Widget]
    modals: dict
    file: str = ""
    line: int = 0

    def get(self, name: str, default=None):
        return self.props.get(name, default)


@dataclass
class AppSpec:
    id: str
    name: str
    domain: str
    package: str
    color: str | None
    start: str
    data: dict
    state: dict
    modals: dict
    screens: dict[str, Screen]
    file: str = ""
    description: str = ""

    def initial_state(self) -> dict:
        return copy.deepcopy(self.state)

    def modal(self, name: str, screen: str | None = None):
        if screen and name in self.screens[screen].modals:
            return self.screens[screen].modals[name]
        return self.modals.get(name)

    def resource_id(self, short: str) -> str:
        return f"{self.package}:id/{short}" if short else ""
