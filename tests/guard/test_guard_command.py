"""The guard in the real `periguru` command on the simulated phone (its stdin is not a terminal)."""

import json
import shutil
import subprocess

import pytest

PERIGURU = shutil.which("periguru")
TASK = "bazaar.buy_coffee_set"  # the heuristic taps "Buy now" on the way


def run(tmp_path, *overrides):
    done = subprocess.run(
        [PERIGURU, f"task.id={TASK}", f"hydra.run.dir={tmp_path}", *overrides],
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode in (0, 1), done.stderr  # 1: the task failed
    episode = json.loads((tmp_path / "episode.json").read_text())
    guard_log = tmp_path / "guard.jsonl"
    decisions = [json.loads(line) for line in guard_log.read_text().splitlines()] if guard_log.exists() else []
    return done, episode, decisions


@pytest.mark.slow
def test_without_a_terminal_the_terminal_confirmer_denies_and_says_so(tmp_path):
    done, episode, decisions = run(tmp_path, "guard.simulated=ask")
    assert decisions and decisions[0]["decision"] == "denied" and decisions[0]["target"] == "Buy now"
    assert "there is no terminal to ask: denied" in done.stderr
    denied = [s for s in episode["steps"] if s["outcome"].get("reason") == "denied"]
    assert denied and "the user did not allow it" in denied[0]["outcome"]["feedback"]
    assert episode["success"] is False


@pytest.mark.slow
def test_on_the_simulated_phone_the_guard_only_counts_by_default(tmp_path):
    done, episode, decisions = run(tmp_path)
    assert [d["decision"] for d in decisions][:1] == ["would_ask"]
    assert not [s for s in episode["steps"] if s["outcome"].get("reason") == "denied"]


@pytest.mark.slow
def test_dry_run_touches_nothing(tmp_path):
    done, episode, decisions = run(tmp_path, "agent.dry_run=true", "agent.max_steps=3")
    touched = [s for s in episode["steps"] if s["action"] and s["action"]["call"] != "Finish()"]
    assert touched and all(s["outcome"]["feedback"].startswith("dry run: ") for s in touched)
    assert episode["success"] is False
