"""Ctrl-C and SIGTERM stop a run between two writes, never inside one.

`install()` (the CLI calls it first) turns SIGINT and SIGTERM into `Interrupted`, a KeyboardInterrupt
that knows its signal and exit status (130, 143). Code that writes files that must agree (a step's
pictures, its line in steps.jsonl and episode.json) runs inside `deferred()`: a signal that arrives
there is held and raised when the block is left, so every file is whole and they all tell the same
story.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """The run was stopped by a signal; `exit_code` is 128 + its number (130 for SIGINT, 143 for SIGTERM)."""

    def __init__(self, signum: int = signal.SIGINT):
        self.signum = signum
        self.signal_name = signal.Signals(signum).name
        self.exit_code = 128 + signum
        super().__init__(f"stopped by {self.signal_name}")


def exit_code_of(interrupt: KeyboardInterrupt) -> int:
    return interrupt.exit_code if isinstance(interrupt, Interrupted) else 128 + signal.SIGINT


class _State:
    depth = 0  # how many deferred() blocks are open
    pending: int | None = None  # a signal that arrived inside one


def _handle(signum: int, frame: FrameType | None) -> None:
    if _State.depth > 0:
        _State.pending = _State.pending or signum
        return
    raise Interrupted(signum)


def install() -> bool:
    """Route SIGINT and SIGTERM through `Interrupted` (only possible in the main thread)."""
    if threading.current_thread() is not threading.main_thread():
        return False
    for signum in SIGNALS:
        signal.signal(signum, _handle)
    return True


@contextmanager
def deferred() -> Iterator[None]:
    """Hold SIGINT/SIGTERM until the block is done; then raise the held one as `Interrupted`."""
    _State.depth += 1
    try:
        yield
    finally:
        _State.depth -= 1
        if _State.depth == 0 and _State.pending is not None:
            signum, _State.pending = _State.pending, None
            raise Interrupted(signum)
