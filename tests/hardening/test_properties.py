"""Properties of the action parser: its time grows linearly with the reply's length, and any
string survives Text(...) printed then parsed."""

from __future__ import annotations

import contextlib
import json
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from periguru.actions import ActionParseError, Text, format_action, parse_action

# Pieces LLM replies (and hostile ones) are made of: calls opened and not closed, quotes, fences.
PIECES = [
    "Tap(",
    'Text("',
    "tap(",
    "'",
    '"',
    "(",
    ")",
    "```",
    "```python\n",
    "\\",
    ",",
    "x=",
    "5",
    "Function: ",
    "\n",
    " ",
    "I'm",
    "Back()",
    "Finish",
    "“",
    "”",
    "Scroll(down",
    "[",
    "]",
]


def best_time(reply: str, runs: int = 3) -> float:
    """The least CPU time (of this process: other jobs on the machine do not count) of a few parses."""
    best = float("inf")
    for _ in range(runs):
        start = time.process_time()
        with contextlib.suppress(ActionParseError):
            parse_action(reply)
        best = min(best, time.process_time() - start)
    return best


def grows_linearly(short: str, long: str, ratio: float, tries: int = 3) -> bool:
    """Whether parsing `long` takes less than `ratio` times `short` in one of a few tries (a timing
    measured on a busy machine can be off once; a quadratic parser is off every time)."""
    return any(best_time(long) < ratio * max(best_time(short), 1e-3) for _ in range(tries))


@pytest.mark.slow
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(PIECES), min_size=1, max_size=12))
def test_parse_time_is_linear_in_the_reply_length(pieces):
    unit = "".join(pieces)
    short = (unit * (4_000 // len(unit) + 1))[:4_000]
    long = (unit * (64_000 // len(unit) + 1))[:64_000]
    # 16 times the text: a linear parser takes about 16 times as long, a quadratic one 256 times.
    # The bound 64 leaves room for a loaded machine; the floor keeps timer noise out of the ratio.
    assert grows_linearly(short, long, 64)


printable = st.text(st.characters(blacklist_categories=("Cs",)), max_size=400)


@settings(max_examples=300, deadline=None)
@given(printable)
def test_any_text_survives_print_then_parse(text):
    printed = format_action(Text(text))
    assert parse_action(printed) == Text(text)
    assert parse_action(f"Thought: I type it.\nFunction: {printed}") == Text(text)
    assert parse_action(f"```\n{printed}\n```") == Text(text)


@settings(max_examples=200, deadline=None)
@given(printable)
def test_text_quoted_by_hand_in_json_is_typed_exactly(text):
    assert parse_action(f"Text(text={json.dumps(text)})") == Text(text)
