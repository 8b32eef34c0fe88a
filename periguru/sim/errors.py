"""Errors in app and task files, and in driving the phone."""

from __future__ import annotations

from ..errors import PeriguruError


class SpecError(PeriguruError):
    """A malformed app or task file; the message starts with `file:line:`."""

    def __init__(self, message: str, file: str = "", line: int = 0):
        self.file, self.line, self.reason = file, line, message
        where = f"{file}:{line}: " if file and line else (f"{file}: " if file else "")
        super().__init__(where + message)


class TaskError(PeriguruError):
    """A task that cannot be set up or replayed (unknown id, a reference step that finds nothing)."""


def where(obj) -> tuple[str, int]:
    """The (file, line) a loaded YAML value came from, or ("", 0)."""
    return getattr(obj, "file", ""), getattr(obj, "line", 0)
