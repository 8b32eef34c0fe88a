"""What a user sees when the arm cannot be used: one line that says what to check."""

import shutil
import subprocess

import pytest
from conftest import write_calibration

PERIGURU = shutil.which("periguru")


def periguru(tmp_path, *overrides):
    return subprocess.run(
        [
            PERIGURU,
            "+rig=dofbot",
            "camera.name=screenshot",
            "rectifier.name=identity",
            "task.id=news.open_top_story",
            f"hydra.run.dir={tmp_path / 'run'}",
            f"+rig.calibration_dir={tmp_path}",
            *overrides,
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.mark.slow
def test_a_missing_arm_bus_is_one_line_that_says_what_to_check(tmp_path):
    write_calibration(tmp_path)
    done = periguru(tmp_path, "rig.i2c_device=/dev/i2c-periguru-test-none")
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1, done.stderr
    assert "the arm's servo bus /dev/i2c-periguru-test-none is not there" in lines[0] and "i2cdetect" in lines[0]
