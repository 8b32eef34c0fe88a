"""Calibration the peripheral way: the arm taps, the camera finds the dots, a homography maps screen
pixels to arm coordinates; saved, reused, and refused with the command to run when missing or stale."""

import json

import numpy as np
import pytest
from conftest import small_settings

from periguru.errors import PeriguruError
from periguru.rig.calibration import CalibrationError, find_dots, require_calibration
from periguru.sim.runtime.phone import Phone
from periguru_mujoco.calibrate import calibrate, ensure_calibrated, file_of, load_calibration
from periguru_mujoco.calibration_screen import CalibrationScreen
from periguru_mujoco.rig import MujocoRig


@pytest.mark.slow
def test_calibration_finds_the_arms_real_base_to_about_a_millimetre():
    rig = MujocoRig(Phone("news"), small_settings())
    calibration = calibrate(rig)
    assert rig.phone.screen_name == "home" and rig.phone.version == 0  # the task's phone was never touched
    truth, uncalibrated = [], []
    for u in np.linspace(60, 1020, 5):
        for v in np.linspace(100, 2240, 7):
            real = np.array(rig.true_screen_to_arm(u, v))
            truth.append(np.linalg.norm(np.array(calibration.to_arm(u, v)) - real) * 1000)
            uncalibrated.append(np.linalg.norm(np.array(rig.nominal_screen_to_arm(u, v)) - real) * 1000)
    assert np.mean(uncalibrated) > 4.0  # the configured base offset: taps would miss by mm
    assert np.mean(truth) < 1.5 and max(truth) < 3.0
    assert 0 < calibration.residual_mm < 2.5 and len(calibration.points) == 25
    rig.close()


@pytest.mark.slow
def test_a_calibration_is_saved_reused_and_stale_for_another_camera(tmp_path):
    settings = small_settings()
    rig = MujocoRig(Phone("news"), settings)
    made = ensure_calibrated(rig)
    path = file_of(rig)
    saved = json.loads(path.read_text())
    assert {"homography", "camera_pose", "nominal_base", "made_at", "residual_mm", "rig_id"} <= set(saved)
    again = ensure_calibrated(rig)  # reused, not remade
    assert again.made_at == made.made_at and again.homography == made.homography
    rig.close()

    moved = small_settings()
    moved.camera.position = [-0.09, -0.02, 0.31]
    moved.calibration.path = str(path)  # the old file, explicitly: made for another camera pose
    other = MujocoRig(Phone("news"), moved)
    with pytest.raises(CalibrationError, match=r"stale.*periguru calibrate \+rig=mujoco"):
        load_calibration(other)
    other.close()


def test_a_missing_calibration_says_how_to_make_one(tmp_path):
    with pytest.raises(CalibrationError, match=r"no calibration.*`periguru calibrate \+rig=mujoco`"):
        require_calibration(tmp_path / "none.json", "abc")
    assert issubclass(CalibrationError, PeriguruError)


def test_the_dots_of_the_calibration_screen_are_found_where_they_were_drawn():
    screen = CalibrationScreen()
    from periguru.sim.runtime.gestures import tap_events

    for point in [(100, 200), (540, 1170), (980, 2100)]:
        screen.touch(tap_events(*point))
    found = sorted(find_dots(screen.screenshot()))
    assert np.allclose(found, sorted(screen.dots), atol=1.5)
