"""The bad-input corpus: every input is handled (a clear error, feedback, or a named bound) within
a generous time limit. The limit is a hang detector, not a speed test."""
from __future__ import annotations

import signal
from contextlib import contextmanager

import pytest

HANG_LIMIT_S = 10


class Hung(Exception):
    pass


@contextmanager
def time_limit(seconds: float = HANG_LIMIT_S):
    """Raise Hung when the block runs longer than `seconds` (SIGALRM: the main thread only)."""
    def on_alarm(signum, frame):
        raise Hung(f"still running after {seconds} s: a hang or unbounded work")

    previous = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@pytest.fixture
def limited():
    return time_limit
