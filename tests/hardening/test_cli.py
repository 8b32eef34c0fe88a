"""The command line under bad configs, failed episodes and signals: the exit status says what
happened (0 success, 1 task failed, 2 usage/config error, 3 runtime error, 130 SIGINT, 143 SIGTERM),
a config error is one message naming the key, the value and what is allowed (no traceback), and an
interrupted run leaves every file whole and consistent. Real subprocesses."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from PIL import Image

pytestmark = pytest.mark.slow

RUN_LIMIT_S = 240  # a hang detector for a whole run on a busy machine, not a speed test
TASK = "task.id=bazaar.free_shipping"


def periguru(tmp_path: Path, *overrides: str) -> subprocess.Popen:
    env = dict(os.environ, PERIGURU_REPLY_CACHE=str(tmp_path / "replies"), PYTHONUNBUFFERED="1")
    env.pop("HYDRA_FULL_ERROR", None)
    return subprocess.Popen(
        [sys.executable, "-m", "periguru.cli", *overrides, f"hydra.run.dir={tmp_path / 'run'}"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


def finished(process: subprocess.Popen) -> tuple[int, str, str]:
    out, err = process.communicate(timeout=RUN_LIMIT_S)
    return process.returncode, out, err


def episode_of(tmp_path: Path) -> dict | None:
    path = tmp_path / "run" / "episode.json"
    return json.loads(path.read_text()) if path.exists() else None


BAD_CONFIGS = {
    "agent.max_steps=abc": ["agent.max_steps", "abc", "Integer"],
    "agent.max_failures=abc": ["agent.max_failures", "abc", "Integer"],
    "agent.max_steps=-1": ["agent.max_steps", "-1", "from 1 to"],
    "agent.max_failures=0": ["agent.max_failures", "0", "at least 1"],
    "phone.height=abc": ["phone.height", "abc", "whole number of pixels"],
    "phone.width=100000": ["phone.width", "100000", "16 to 10000"],
    "seed=abc": ["seed", "abc", "whole number"],
    "seed=1.5": ["seed", "1.5", "whole number"],
}


@pytest.mark.parametrize("override", BAD_CONFIGS)
def test_a_wrong_value_is_one_message_before_the_episode(tmp_path, override):
    status, out, err = finished(periguru(tmp_path, TASK, override))
    assert status == 2, err
    assert "Traceback" not in err and "Traceback" not in out
    message = [line for line in err.splitlines() if line.startswith("periguru: error:")]
    assert len(message) == 1, err
    for words in BAD_CONFIGS[override]:
        assert words in err, err
    assert episode_of(tmp_path) is None  # nothing was started, so nothing says "running"


def test_a_group_file_that_does_not_parse_is_named_with_its_line(tmp_path):
    group = tmp_path / "conf" / "llm"
    group.mkdir(parents=True)
    (group / "broken.yaml").write_text("name: heuristic\n  bad: [unclosed\n")
    status, out, err = finished(
        periguru(tmp_path, TASK, f"hydra.searchpath=[file://{tmp_path / 'conf'}]", "+llm=broken")
    )
    assert status == 2 and "Traceback" not in err
    assert f"{group / 'broken.yaml'}:2: the YAML does not parse" in err


def test_a_failed_task_exits_1_and_a_stage_error_3(tmp_path):
    status, out, err = finished(periguru(tmp_path / "failed", TASK, "llm.name=scripted"))  # Finish() at once
    assert status == 1 and "FAILURE" in out
    other_prompt = tmp_path / "error" / "replies" / "fake" / "stub" / "00" / "other.json"
    other_prompt.parent.mkdir(parents=True)  # a cache with one reply, to another prompt: a miss mid-episode
    other_prompt.write_text(json.dumps({"model": "stub", "text": "Finish()"}))
    status, out, err = finished(periguru(tmp_path / "error", TASK, "llm.name=replay", "agent.max_steps=1"))
    assert status == 3, out + err
    assert episode_of(tmp_path / "error")["result"] == "error"


def test_a_solved_task_exits_0(tmp_path):
    status, out, err = finished(periguru(tmp_path, TASK, "agent.max_steps=4"))
    assert status == 0 and "SUCCESS" in out, out + err


def wait_for_a_step(process: subprocess.Popen) -> None:
    deadline = time.monotonic() + RUN_LIMIT_S
    while time.monotonic() < deadline:
        line = process.stdout.readline()
        if "step  1" in line:
            return
        if not line and process.poll() is not None:
            raise AssertionError(f"the run ended before its first step: {process.stderr.read()}")
    raise AssertionError("no step within the time limit")


@pytest.mark.parametrize("signum, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupt_is_one_line_and_every_file_is_whole(tmp_path, signum, status):
    process = periguru(
        tmp_path, TASK, "llm.name=scripted", "+llm.then='Scroll(down)'", "agent.max_steps=200", "agent.max_failures=200"
    )
    wait_for_a_step(process)
    time.sleep(0.7)  # somewhere inside a later step
    process.send_signal(signum)
    code, out, err = finished(process)
    assert code == status, err
    assert "Traceback" not in err
    assert [line for line in err.splitlines() if line.strip()] == [
        f"periguru: stopped by {signal.Signals(signum).name}; the episode so far is in {tmp_path / 'run'}"
    ]
    run = tmp_path / "run"
    episode = episode_of(tmp_path)
    lines = [json.loads(line) for line in (run / "steps.jsonl").read_text().splitlines()]
    assert episode["result"] == "interrupted" and signal.Signals(signum).name in episode["reason"]
    assert [s["index"] for s in episode["steps"]] == [s["index"] for s in lines] == list(range(len(lines)))
    for step in lines:
        for name in (step["screenshot"], step["screenshot"].replace(".png", "_raw.png")):
            with Image.open(run / name) as picture:
                picture.load()  # whole, not truncated
    assert not list(run.glob("*.tmp"))
