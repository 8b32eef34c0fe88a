"""Element labels: numbered boxes drawn on the screenshot, plus a short list of what each number is."""

from __future__ import annotations

from .. import hookimpl
from ..annotate import draw_elements
from ..episode import Step
from ..screen import Screen
from ..stages import PromptParts


def _line(element) -> str:
    content = f' "{element.content}"' if element.content else ""
    return f"{element.id}: {element.cls}{content}"


class LabelsFormatter:
    def __init__(self, leaves_only: bool = True):
        self.leaves_only = leaves_only

    def render(self, screen: Screen, history: list[Step]) -> PromptParts:
        elements = [e for e in screen.walk() if not (self.leaves_only and e.children)]
        text = "\n".join(_line(e) for e in elements) or "(nothing was recognised on the screen)"
        image = draw_elements(screen.image, screen.elements, self.leaves_only) if screen.image is not None else None
        return PromptParts(
            screen_text="Numbered elements (the numbers are drawn on the screenshot):\n" + text,
            image=image,
            legend="Here id is the number labelling an element.",
        )


@hookimpl
def register_formatters(register):
    register("labels", LabelsFormatter)
