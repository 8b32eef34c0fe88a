"""`privacy.redact=true`: the LLM backend gets the prompt with private text masked and the same
blurred on its picture, so nothing private leaves with a remote model (or lands in the reply cache)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from ..screen import Screen
from ..stages import Llm, Prompt, Reply
from .redact import blur_boxes, private_boxes, redact_text


def redact_screen(screen: Screen) -> Screen:
    def masked(element):
        text = redact_text(element.text)[0] if element.text else element.text
        return replace(element, text=text, children=[masked(c) for c in element.children])

    return replace(screen, elements=[masked(e) for e in screen.elements])


def redact_prompt(prompt: Prompt) -> Prompt:
    image = prompt.image
    if image is not None:
        boxes = private_boxes(prompt.screen.walk())
        if boxes:
            sx = image.shape[1] / (prompt.screen.width or image.shape[1])
            sy = image.shape[0] / (prompt.screen.height or image.shape[0])
            image = blur_boxes(image, boxes, (sx, sy))
    return replace(
        prompt,
        text=redact_text(prompt.text)[0],
        system=redact_text(prompt.system)[0],
        image=image,
        screen=redact_screen(prompt.screen),
    )


class RedactingLlm:
    """Wraps a backend; `start` and any other attribute are the backend's own."""

    def __init__(self, inner: Llm):
        self.inner = inner

    def decide(self, prompt: Prompt) -> Reply:
        return self.inner.decide(redact_prompt(prompt))

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)


def with_redaction(llm: Llm, cfg: Any) -> Llm:
    privacy = cfg.get("privacy") or {}
    return RedactingLlm(llm) if privacy.get("redact", False) else llm
