"""Nothing done is lost: a bug in a stage still leaves episode.json saying "error", and a signal
that arrives while a step is written is held until its files are whole and agree."""

from __future__ import annotations

import json
import os
import signal

import numpy as np
import pytest
from hardening_helpers import RecordingActuatorFake, ScriptedLlmFake, Still

from periguru.agent import Agent, AgentSettings, Stages
from periguru.interrupts import Interrupted, deferred, install
from periguru.recorder import EpisodeRecorder


def stages(**replace) -> Stages:
    still = Still()
    parts = {
        "camera": still,
        "rectifier": still,
        "perception": still,
        "formatter": still,
        "retriever": still,
        "llm": ScriptedLlmFake(['Scroll("down")']),
        "actuator": RecordingActuatorFake(),
    }
    parts.update(replace)
    return Stages(**parts)


class BrokenLlmFake:
    def decide(self, prompt):
        raise ValueError("a bug in a backend")


def test_a_bug_in_a_stage_leaves_the_record_saying_error(tmp_path):
    agent = Agent(stages(llm=BrokenLlmFake()), AgentSettings(max_steps=3), EpisodeRecorder(tmp_path))
    with pytest.raises(ValueError):
        agent.run("open the menu")
    episode = json.loads((tmp_path / "episode.json").read_text())
    assert episode["result"] == "error" and "ValueError: a bug in a backend" in episode["reason"]


class SignalWhileRecordingFake(EpisodeRecorder):
    """A recorder that gets SIGTERM in the middle of writing the second step."""

    def record(self, episode, step, screen, frame=None):
        if step.index == 1:
            os.kill(os.getpid(), signal.SIGTERM)
        super().record(episode, step, screen, frame)


@pytest.fixture
def handlers():
    saved = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    assert install()
    yield
    for signum, handler in saved.items():
        signal.signal(signum, handler)


def test_a_signal_during_a_write_waits_until_the_files_agree(tmp_path, handlers):
    agent = Agent(stages(), AgentSettings(max_steps=10), SignalWhileRecordingFake(tmp_path))
    with pytest.raises(Interrupted) as caught:
        agent.run("scroll")
    assert caught.value.exit_code == 143
    episode = json.loads((tmp_path / "episode.json").read_text())
    lines = [json.loads(line) for line in (tmp_path / "steps.jsonl").read_text().splitlines()]
    assert episode["result"] == "interrupted" and "SIGTERM" in episode["reason"]
    assert len(episode["steps"]) == len(lines) == 2  # the step being written was finished, no more
    assert sorted(p.name for p in tmp_path.glob("step_*.png")) == [
        "step_00.png",
        "step_00_raw.png",
        "step_01.png",
        "step_01_raw.png",
    ]
    assert not list(tmp_path.glob("*.tmp"))


def test_deferred_holds_the_signal_until_the_block_ends(handlers):
    done = []
    with pytest.raises(Interrupted) as caught, deferred():
        os.kill(os.getpid(), signal.SIGINT)
        done.append(np.zeros(3).sum())  # still runs: the signal waits
    assert done == [0.0] and caught.value.exit_code == 130
