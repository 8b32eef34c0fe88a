"""A whole episode on a phone over adb — here a FAKE adb backed by the simulated phone
(fake_adb.py, fake_adb_server.py): the real `periguru` command, the real adb plugin, and every
screenshot and touch through `adb` subprocesses, as with a phone on a cable."""

import json
import shutil
import subprocess

import pytest

PERIGURU = shutil.which("periguru")


def run_periguru(fake, run_dir, *overrides):
    command = [PERIGURU, "+rig=adb", f"hydra.run.dir={run_dir}", "+actuator.settle_s=0", *overrides]
    return subprocess.run(command, env=fake.env, capture_output=True, text=True, timeout=600)


@pytest.mark.slow
def test_the_heuristic_solves_a_task_on_the_phone_over_adb(fake_adb, tmp_path):
    fake = fake_adb(task="news.open_top_story")
    done = run_periguru(fake, tmp_path / "run", "task.id=news.open_top_story")
    assert done.returncode == 0, done.stderr
    status = fake.status()
    assert status["solved"], (status["screen"], done.stdout)
    episode = json.loads((tmp_path / "run" / "episode.json").read_text())
    assert episode["result"] == "finished"
    shells = [c for c in status["commands"] if c[:3] == ["-s", "FAKE0001", "shell"]]
    assert ["-s", "FAKE0001", "exec-out", "screencap", "-p"] in status["commands"]
    assert any(c[3].startswith("input tap ") for c in shells)
    assert ["-s", "FAKE0001", "shell", "wm size"] in status["commands"]


@pytest.mark.slow
def test_a_phone_lost_mid_episode_ends_it_with_one_line_and_keeps_the_steps(fake_adb, tmp_path):
    fake = fake_adb(task="news.open_top_story")
    fake.control("lose-after", "1")  # one screenshot, then the cable is pulled
    done = run_periguru(fake, tmp_path / "run", "task.id=news.open_top_story")
    episode = json.loads((tmp_path / "run" / "episode.json").read_text())
    assert episode["result"] == "error"
    assert "lost the phone FAKE0001" in episode["reason"] and "adb devices" in episode["reason"]
    assert len(episode["steps"]) == 1 and (tmp_path / "run" / "step_00.png").exists()
    assert len((tmp_path / "run" / "steps.jsonl").read_text().splitlines()) == 1
    assert "lost the phone FAKE0001" in done.stdout + done.stderr
