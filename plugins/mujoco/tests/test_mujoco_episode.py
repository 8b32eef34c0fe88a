"""The one switch, end to end in subprocesses: `periguru calibrate +rig=mujoco`, then an episode through
camera -> markers rectifier -> perception -> heuristic -> arm (`periguru +rig=mujoco task.id=...`)."""

import json
import os
import subprocess
import sys

import pytest

SMALL = ["rig.camera.width=960", "rig.camera.height=540"]


pytestmark = pytest.mark.slow  # calibrates a rig or runs an episode in a subprocess


def periguru(*args, env, cwd):
    return subprocess.run(
        [sys.executable, "-m", "periguru.cli", *args], capture_output=True, text=True, timeout=600, env=env, cwd=cwd
    )


def test_an_episode_runs_through_the_rig_after_calibrating(tmp_path):
    env = {**os.environ, "PERIGURU_CALIBRATION_DIR": str(tmp_path / "calibration"), "MUJOCO_GL": "egl"}
    refused = periguru(
        "+rig=mujoco", *SMALL, "task.id=news.open_top_story", f"hydra.run.dir={tmp_path / 'a'}", env=env, cwd=tmp_path
    )
    assert refused.returncode == 2 and "periguru calibrate +rig=mujoco" in refused.stderr
    assert "Traceback" not in refused.stderr

    made = periguru("calibrate", "+rig=mujoco", *SMALL, f"hydra.run.dir={tmp_path / 'c'}", env=env, cwd=tmp_path)
    assert made.returncode == 0, made.stderr
    assert "Calibration written to" in made.stdout and len(list((tmp_path / "calibration").glob("*.json"))) == 1

    run = periguru(
        "+rig=mujoco", *SMALL, "task.id=news.open_top_story", f"hydra.run.dir={tmp_path / 'b'}", env=env, cwd=tmp_path
    )
    assert run.returncode == 0, run.stderr
    assert "SUCCESS" in run.stdout, run.stdout
    episode = json.loads((tmp_path / "b" / "episode.json").read_text())
    assert episode["config"]["camera"]["name"] == "mujoco" and episode["config"]["actuator"]["name"] == "mujoco"
    assert episode["config"]["rectifier"]["name"] == "markers"
    assert episode["steps"][0]["outcome"]["changed"] is True
