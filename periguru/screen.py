"""Frames from a camera and the structured screens perception builds from them."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .elements import Element
from .errors import NoElementError


@dataclass
class Frame:
    """One camera picture (RGB, HxWx3 uint8) and where it came from."""

    image: np.ndarray
    source: str = ""
    timestamp: float = 0.0


@dataclass
class Screen:
    """A perceived screen: the element tree, the reading order and per-stage timings.

    `elements` holds the roots of the tree; `order` lists element ids in reading order.
    The screenshot itself is not serialised: episodes store it as a PNG next to the JSON.
    """

    image: np.ndarray | None
    width: int
    height: int
    elements: list[Element] = field(default_factory=list)
    order: list[int] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)

    @classmethod
    def of_image(cls, image: np.ndarray) -> Screen:
        return cls(image=image, width=int(image.shape[1]), height=int(image.shape[0]))

    def walk(self) -> Iterator[Element]:
        for root in self.elements:
            yield from root.walk()

    def find(self, element_id: int) -> Element | None:
        return next((e for e in self.walk() if e.id == element_id), None)

    def element(self, element_id: int) -> Element:
        """The element with this id; NoElementError (which says what the ids are) when there is none.
        The one check of an element id: the agent's before acting, an actuator's when it looks one up."""
        found = self.find(element_id)
        if found is None:
            ids = self.ids()
            known = f"ids on this screen run from {min(ids)} to {max(ids)}" if ids else "the screen shows no elements"
            raise NoElementError(f"there is no element {element_id} on this screen ({known})")
        return found

    def ids(self) -> list[int]:
        return [e.id for e in self.walk()]

    @property
    def keyboard(self) -> Element | None:
        return next((e for e in self.walk() if e.cls == "Keyboard"), None)

    def to_dict(self) -> dict[str, Any]:
        return {
            "width": self.width,
            "height": self.height,
            "elements": [e.to_dict() for e in self.elements],
            "order": list(self.order),
            "timings": dict(self.timings),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any], image: np.ndarray | None = None) -> Screen:
        return cls(
            image=image,
            width=int(data["width"]),
            height=int(data["height"]),
            elements=[Element.from_dict(e) for e in data.get("elements", [])],
            order=[int(i) for i in data.get("order", [])],
            timings={k: float(v) for k, v in data.get("timings", {}).items()},
        )
