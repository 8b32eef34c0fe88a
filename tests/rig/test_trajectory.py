"""Trajectories: hover -> descend -> press -> hold -> lift, swipes along the glass, under speed limits."""
import numpy as np
import pytest

from periguru.rig.kinematics import ArmGeometry, UnreachableError, forward
from periguru.rig.trajectory import Motion, Planner, move_time

ARM = ArmGeometry()
GLASS_Z, TIP = 0.012, 0.003


def planner():
    return Planner(ARM, GLASS_Z, TIP, Motion())


def park():
    return np.radians([90, -20, 60, 60, 0])


def test_a_press_hovers_descends_holds_and_lifts():
    trajectory = planner().press(park(), 0.12, 0.0, hold=0.15, final=park())
    labels = [k.label for k in trajectory.keyframes]
    assert labels == ["start", "hover", "press", "hold", "lift", "park"]
    frames = {k.label: k for k in trajectory.keyframes}
    assert frames["hold"].t - frames["press"].t == pytest.approx(0.15)
    hover, pressed = forward(ARM, frames["hover"].q).tip, forward(ARM, frames["press"].q).tip
    assert hover[2] == pytest.approx(GLASS_Z + TIP + 0.02)
    assert pressed[2] == pytest.approx(GLASS_Z + TIP - Motion().press_depth)
    assert np.allclose(hover[:2], pressed[:2]) and np.allclose(pressed[:2], [0.12, 0.0])


def test_no_servo_moves_faster_than_its_limit():
    trajectory = planner().swipe(park(), (0.10, -0.05), (0.13, 0.05), final=park())
    for a, b in zip(trajectory.keyframes, trajectory.keyframes[1:]):
        speed = np.abs(b.q - a.q) / max(b.t - a.t, 1e-12)
        assert np.all(speed <= np.asarray(ARM.max_speed) + 1e-9)
    assert move_time(ARM, np.zeros(5), np.radians([90, 0, 0, 0, 0])) == pytest.approx(1.0)


def test_a_swipe_stays_on_the_glass_along_its_line():
    trajectory = planner().swipe(park(), (0.10, -0.05), (0.13, 0.05))
    on_glass = [k for k in trajectory.keyframes if k.label in ("press", "path", "rest")]
    assert len(on_glass) > 10
    for k in on_glass:
        tip = forward(ARM, k.q).tip
        assert tip[2] == pytest.approx(GLASS_Z + TIP - Motion().press_depth)
        # on the line from p0 to p1
        assert abs((tip[0] - 0.10) * 0.10 - (tip[1] + 0.05) * 0.03) < 1e-9


def test_sampling_interpolates_between_keyframes():
    trajectory = planner().move(np.zeros(5), np.radians([45, 0, 0, 0, 0]))
    assert np.allclose(trajectory.at(trajectory.duration / 2), np.radians([22.5, 0, 0, 0, 0]))
    assert np.allclose(trajectory.at(99), trajectory.end)


def test_an_unreachable_press_fails_before_any_motion():
    with pytest.raises(UnreachableError):
        planner().press(park(), 0.6, 0.0, hold=0.15)
