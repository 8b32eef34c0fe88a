"""The DOFBOT actuator against a FAKE servo bus that records every command and checks the servos'
ranges and speeds (fake_bus.py): where the stylus goes, how deep, how fast, and how it stops."""

import numpy as np
import pytest
from conftest import HEIGHT, WIDTH, true_arm_point
from periguru_dofbot.arm import EmergencyStop
from periguru_dofbot.protocol import angle_of, position, write_six

from periguru.actions import LongPress, Scroll, Tap
from periguru.errors import PluginError
from periguru.geometry import Point
from periguru.rig.kinematics import ArmGeometry, forward
from periguru.screen import Screen

SCREEN = Screen(image=None, width=WIDTH, height=HEIGHT)
GEOMETRY = ArmGeometry(lower=(-1.6,) * 5, upper=(1.6,) * 5)  # forward kinematics only


def tip_of(command) -> np.ndarray:
    """The stylus tip of a command, read back from its servo angles (all signs 1, offsets 0)."""
    q = np.radians(np.array(command.angles[:5]) - 90.0)
    return forward(GEOMETRY, q).tip


def test_arm_lib_registers_and_positions():
    assert write_six([90, 90, 90, 90, 90, 90], 500) == [
        (0x1E, [0x01, 0xF4]),
        (0x1D, [0x07, 0xD0] * 4 + [0x05, 0xCE] + [0x07, 0xD0]),
    ]
    assert position(2, 0) == 3100 and position(1, 0) == 900  # servos 2-4 are mirrored
    for servo in range(1, 7):
        assert abs(angle_of(servo, position(servo, 47.3)) - 47.3) < 0.1
    with pytest.raises(ValueError):
        position(1, 181)


def test_a_tap_lands_where_the_calibration_says_and_presses_only_as_deep_as_set(fake_rig):
    actuator, bus = fake_rig(press_depth=0.003)
    homed = len(bus.commands)
    assert bus.torque and bus.commands[0].angles == pytest.approx([90, 90, 90, 90, 90, 150], abs=0.1)
    outcome = actuator.perform(Tap(Point(300, 700)), SCREEN)
    assert outcome.ok
    tips = [tip_of(c) for c in bus.commands[homed:]]
    deepest = min(tips, key=lambda tip: tip[2])
    assert np.hypot(*(deepest[:2] - true_arm_point(300, 700))) < 0.001  # within a millimetre
    assert deepest[2] == pytest.approx(0.012 + 0.004 - 0.003, abs=0.0005)
    assert bus.commands[-1].angles[:5] == pytest.approx([90] * 5, abs=0.1)  # parked again, out of the camera's way


def test_every_move_keeps_to_the_speed_limit_and_swipes_move_along_the_glass(fake_rig):
    actuator, bus = fake_rig(max_servo_speed_dps=60.0)
    bus.max_speed_dps = 60.0  # the fake checks every command against the same limit
    assert actuator.perform(Scroll("down"), SCREEN).ok
    assert actuator.perform(LongPress(Point(540, 1200)), SCREEN).ok
    touching = [tip_of(c) for c in bus.commands if tip_of(c)[2] < 0.016]
    assert max(t[0] for t in touching) - min(t[0] for t in touching) > 0.05  # a swipe of several cm


def test_a_target_outside_the_workspace_is_refused_before_the_arm_moves(fake_rig):
    actuator, bus = fake_rig(workspace=[-0.05, 0.15, -0.16, 0.16, 0.46])
    sent = len(bus.commands)
    outcome = actuator.perform(Tap(Point(540, 100)), SCREEN)  # the top of the screen, 25.7 cm out
    assert not outcome.ok and outcome.reason == "unreachable" and "workspace" in outcome.feedback
    assert len(bus.commands) == sent


def test_a_press_deeper_than_the_limit_cannot_be_configured(fake_rig):
    with pytest.raises(PluginError, match="max_press_depth"):
        fake_rig(press_depth=0.01, max_press_depth=0.008)


def test_the_stop_file_halts_the_motion_and_lifts_the_stylus(fake_rig, tmp_path):
    actuator, bus = fake_rig()
    stop = tmp_path / "STOP"
    started = bus.clock

    def press_the_button(now):
        if now > started + 0.9 and not stop.exists():  # mid-tap, the stylus on its way down or pressing
            stop.touch()

    bus.on_wait = press_the_button
    with pytest.raises(EmergencyStop, match="stop file"):
        actuator.perform(Tap(Point(540, 1170)), SCREEN)
    lift, before = tip_of(bus.commands[-1]), tip_of(bus.commands[-2])
    assert lift[2] >= before[2] + 0.029 and np.hypot(*(lift[:2] - before[:2])) < 0.002  # straight up
    sent = len(bus.commands)
    with pytest.raises(EmergencyStop, match="remove it"):
        actuator.perform(Tap(Point(540, 1170)), SCREEN)
    assert len(bus.commands) == sent  # while the file is there nothing moves


def test_ctrl_c_lifts_the_stylus_too(fake_rig):
    actuator, bus = fake_rig()
    started = bus.clock

    def ctrl_c(now):
        if now > started + 1.0:
            bus.on_wait = None
            raise KeyboardInterrupt

    bus.on_wait = ctrl_c
    with pytest.raises(KeyboardInterrupt):
        actuator.perform(Tap(Point(540, 1170)), SCREEN)
    assert tip_of(bus.commands[-1])[2] >= tip_of(bus.commands[-2])[2] + 0.029


def test_without_a_calibration_it_says_how_to_make_one(fake_rig, tmp_path):
    from periguru.rig.calibration import CalibrationError

    with pytest.raises(CalibrationError, match=r"periguru calibrate \+rig=dofbot"):
        fake_rig(calibration_dir=str(tmp_path / "elsewhere"))


def test_with_the_stop_file_there_the_arm_does_not_start(fake_rig, tmp_path):
    from periguru.errors import HardwareError

    (tmp_path / "STOP").touch()
    with pytest.raises(HardwareError, match="remove it to let the arm move"):
        fake_rig()
