"""The ground truth: a UIAutomator-like tree of what is on screen. For evaluation and training only."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

from ...geometry import Box


@dataclass(eq=False)
class Node:
    cls: str  # Android class, e.g. android.widget.TextView
    vins: str  # periguru.elements class, or "" for layout containers
    bounds: Box  # visible bounds in screen pixels
    text: str = ""
    content_desc: str = ""
    resource_id: str = ""
    clickable: bool = False
    long_clickable: bool = False
    scrollable: bool = False
    checkable: bool = False
    checked: bool = False
    selected: bool = False
    focused: bool = False
    enabled: bool = True
    hint: str = ""
    list_id: str = ""
    index: int | None = None
    key: str = ""
    children: list[Node] = field(default_factory=list)
    # Internal to the phone (not in to_dict): how a touch is handled, where the node may be clipped,
    # which glyph an icon shows.
    on_tap: Callable | None = field(default=None, repr=False)
    on_long_press: Callable | None = field(default=None, repr=False)
    hit: Box | None = field(default=None, repr=False)
    clip: Box | None = field(default=None, repr=False)
    full: Box | None = field(default=None, repr=False)  # the bounds before clipping
    icon: str = field(default="", repr=False)  # Material Icons name, for training labellers

    @property
    def fully_visible(self) -> bool:
        full = self.full or self.bounds
        return (
            self.bounds.x0 <= full.x0 + 1
            and self.bounds.y0 <= full.y0 + 1
            and self.bounds.x1 >= full.x1 - 1
            and self.bounds.y1 >= full.y1 - 1
        )

    @property
    def short_id(self) -> str:
        return self.resource_id.split(":id/", 1)[-1] if self.resource_id else ""

    @property
    def interactive(self) -> bool:
        return self.clickable or self.long_clickable or self.scrollable

    def walk(self) -> Iterator[Node]:
        yield self
        for child in self.children:
            yield from child.walk()

    def to_dict(self) -> dict:
        data = {"cls": self.cls, "vins": self.vins, "bounds": self.bounds.to_list()}
        for name in ("text", "content_desc", "resource_id", "hint", "list_id", "key"):
            if getattr(self, name):
                data[name] = getattr(self, name)
        for name in ("clickable", "long_clickable", "scrollable", "checkable", "checked", "selected", "focused"):
            if getattr(self, name):
                data[name] = True
        if not self.enabled:
            data["enabled"] = False
        if self.index is not None:
            data["index"] = self.index
        if self.children:
            data["children"] = [c.to_dict() for c in self.children]
        return data

    def describe(self) -> str:
        bits = [self.vins or self.cls.rsplit(".", 1)[-1]]
        if self.text:
            bits.append(repr(self.text))
        if self.content_desc:
            bits.append(f"desc={self.content_desc!r}")
        if self.short_id:
            bits.append(f"id={self.short_id}")
        bits.append(str(tuple(round(v) for v in self.bounds.to_list())))
        return " ".join(bits)


def walk_all(roots) -> Iterator[Node]:
    for root in roots:
        yield from root.walk()


def dump(roots, indent: int = 0) -> str:
    lines = []
    for node in roots:
        lines.append(" " * indent + node.describe())
        lines.append(dump(node.children, indent + 2)) if node.children else None
    return "\n".join(line for line in lines if line)
