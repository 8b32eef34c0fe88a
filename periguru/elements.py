"""Screen elements: what perception finds and the prompt refers to by id."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from .geometry import Box

WIDGET_CLASSES = (
    "Text",
    "Icon",
    "Image",
    "TextButton",
    "EditText",
    "CheckedTextView",
    "Switch",
    "PageIndicator",
    "UpperTaskBar",
    "Modal",
    "Drawer",
    "BackgroundImage",
)
GROUP_CLASSES = ("List", "ListItem", "Keyboard")
ELEMENT_CLASSES = WIDGET_CLASSES + GROUP_CLASSES
CONTAINER_CLASSES = ("List", "ListItem", "Modal", "Drawer", "UpperTaskBar", "Keyboard", "BackgroundImage")


@dataclass
class Element:
    id: int
    cls: str
    box: Box
    text: str = ""
    label: str = ""
    score: float = 1.0
    children: list[Element] = field(default_factory=list)
    source: str = ""

    @property
    def content(self) -> str:
        """What the element says or means: its text, else its icon label."""
        return self.text or self.label

    def walk(self) -> Iterator[Element]:
        yield self
        for child in self.children:
            yield from child.walk()

    def to_dict(self) -> dict[str, Any]:
        data: dict[str, Any] = {"id": self.id, "cls": self.cls, "box": self.box.to_list()}
        if self.text:
            data["text"] = self.text
        if self.label:
            data["label"] = self.label
        if self.score != 1.0:
            data["score"] = self.score
        if self.source:
            data["source"] = self.source
        if self.children:
            data["children"] = [child.to_dict() for child in self.children]
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Element:
        return cls(
            id=int(data["id"]),
            cls=data["cls"],
            box=Box.from_list(data["box"]),
            text=data.get("text", ""),
            label=data.get("label", ""),
            score=float(data.get("score", 1.0)),
            source=data.get("source", ""),
            children=[cls.from_dict(c) for c in data.get("children", [])],
        )
