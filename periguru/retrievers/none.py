"""Retriever `none`: no example in the prompt."""

from __future__ import annotations

from .. import hookimpl
from ..stages import Example


class NoRetriever:
    def nearest(self, task: str, app: str = "") -> list[Example]:
        return []


@hookimpl
def register_retrievers(register):
    register("none", NoRetriever)
