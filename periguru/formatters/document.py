"""The paper's HTML-like screen document: nested by the element tree, each with id, class, content."""

from __future__ import annotations

from html import escape

from .. import hookimpl
from ..elements import CONTAINER_CLASSES, Element
from ..episode import Step
from ..screen import Screen
from ..stages import PromptParts


def _attributes(element: Element) -> str:
    return f'id={element.id} class="{element.cls}"'


def _render(element: Element, depth: int, lines: list[str]) -> None:
    pad = " " * depth
    content = escape(element.content, quote=False)
    if element.cls in CONTAINER_CLASSES or element.children:
        if element.cls == "Keyboard":
            lines.append(f"{pad}<div {_attributes(element)}>on-screen keyboard</div>")
            return
        head = f"{pad}<div {_attributes(element)}>" + (content if content else "")
        if not element.children:
            lines.append(head + "</div>")
            return
        lines.append(head)
        for child in element.children:
            _render(child, depth + 1, lines)
        lines.append(f"{pad}</div>")
    elif element.cls == "EditText":
        lines.append(f'{pad}<input {_attributes(element)} value="{escape(element.content)}">')
    elif element.cls in ("TextButton",):
        lines.append(f"{pad}<button {_attributes(element)}>{content}</button>")
    elif element.cls in ("Image", "BackgroundImage") and not content:
        lines.append(f"{pad}<img {_attributes(element)}>")
    else:
        lines.append(f"{pad}<p {_attributes(element)}>{content}</p>")


def render_document(screen: Screen) -> str:
    lines: list[str] = []
    for root in screen.elements:
        _render(root, 0, lines)
    return "\n".join(lines) if lines else "(nothing was recognised on the screen)"


class DocumentFormatter:
    """`<div id=3 class="List"> <div id=4 class="ListItem"> <p id=5 class="Icon">call</p> ...`"""

    def render(self, screen: Screen, history: list[Step]) -> PromptParts:
        return PromptParts(
            screen_text=render_document(screen),
            image=screen.image,
            legend="Here id is the id of an element in the screen document above.",
        )


@hookimpl
def register_formatters(register):
    register("document", DocumentFormatter)
