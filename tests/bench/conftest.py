"""The MuJoCo rig for the benchmark's tests: calibrated once per session in a private folder."""

import importlib.util
import os
import subprocess
import sys

import pytest


@pytest.fixture(scope="session")
def calibrated_rig_env(tmp_path_factory):
    """The environment a `+rig=mujoco` subprocess needs: PERIGURU_CALIBRATION_DIR holding a fresh
    calibration of the default rig (`periguru calibrate +rig=mujoco`)."""
    if importlib.util.find_spec("periguru_mujoco") is None:
        pytest.skip("the MuJoCo rig (plugins/mujoco, periguru-mujoco) is not installed: bash scripts/setup.sh --mujoco")
    folder = tmp_path_factory.mktemp("rig")
    env = dict(os.environ, PERIGURU_CALIBRATION_DIR=str(folder / "calibration"))
    done = subprocess.run(
        [sys.executable, "-m", "periguru.cli", "calibrate", "+rig=mujoco", f"hydra.run.dir={folder / 'calibrate'}"],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=900,
        env=env,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return env
