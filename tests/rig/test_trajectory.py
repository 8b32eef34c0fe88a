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


def test_a_press_hovers_descends_straight_holds_and_lifts():
    trajectory = planner().press(park(), 0.12, 0.0, hold=0.15, final=park())
    frames = trajectory.keyframes
    labels = [k.label for k in frames if k.label != "path"]
    assert labels == ["start", "hover", "descend", "settle", "press", "hold", "lift", "park"]
    hold = next(i for i, k in enumerate(frames) if k.label == "hold")
    assert frames[hold].t - frames[hold - 1].t == pytest.approx(0.15)
    hover, pressed = forward(ARM, frames[1].q).tip, forward(ARM, frames[hold].q).tip
    assert hover[2] == pytest.approx(GLASS_Z + TIP + 0.02)
    assert pressed[2] == pytest.approx(GLASS_Z + TIP - Motion().press_depth)
    for k in frames[1:-1]:  # every waypoint from hover to lift lies over the target
        assert np.allclose(forward(ARM, k.q).tip[:2], [0.12, 0.0], atol=1e-9)


def test_no_servo_moves_faster_than_its_limit():
    trajectory = planner().swipe(park(), (0.10, -0.05), (0.13, 0.05), final=park())
    for a, b in zip(trajectory.keyframes, trajectory.keyframes[1:]):
        speed = np.abs(b.q - a.q) / max(b.t - a.t, 1e-12)
        assert np.all(speed <= np.asarray(ARM.max_speed) + 1e-9)
    assert move_time(ARM, np.zeros(5), np.radians([90, 0, 0, 0, 0])) == pytest.approx(1.0)


def test_a_swipe_stays_on_the_glass_along_its_line():
    trajectory = planner().swipe(park(), (0.10, -0.05), (0.13, 0.05))
    frames = trajectory.keyframes
    first = max(i for i, k in enumerate(frames) if k.label == "press")
    first = next(i for i in range(first, len(frames)) if forward(ARM, frames[i].q).tip[2] < GLASS_Z + TIP - 0.0059)
    last = next(i for i, k in enumerate(frames) if k.label == "rest")
    on_glass = frames[first : last + 1]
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
