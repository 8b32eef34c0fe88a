"""Forward and inverse kinematics of the DOFBOT-class arm: round trips, limits, unreachable targets."""

import math

import numpy as np
import pytest

from periguru.errors import PeriguruError
from periguru.rig.kinematics import JOINTS, ArmGeometry, BasePose, UnreachableError, forward, reachable, solve, tilt_of

ARM = ArmGeometry()
GLASS = 0.015  # the tip ball's centre when it rests on the glass


def screen_targets():
    """The screen of the rig: 71 x 154 mm, its centre 12 cm in front of the base."""
    for dx in np.linspace(-0.0355, 0.0355, 5):
        for dy in np.linspace(-0.077, 0.077, 7):
            for z in (GLASS, GLASS + 0.02):
                yield np.array([0.12 + dx, dy, z])


def test_the_zero_pose_stands_straight_up():
    pose = forward(ARM, np.zeros(5))
    assert np.allclose(pose.tip, [0, 0, ARM.shoulder_height + ARM.upper_arm + ARM.forearm + ARM.hand])
    assert np.allclose(pose.direction, [0, 0, 1])


@pytest.mark.parametrize("target", list(screen_targets()))
def test_ik_then_fk_returns_the_target_within_limits_and_the_stylus_nearly_vertical(target):
    q = solve(ARM, target)
    assert ARM.within_limits(q)
    pose = forward(ARM, q)
    assert np.allclose(pose.tip, target, atol=1e-9)
    assert pose.tilt < math.radians(25)


def test_a_target_near_the_base_keeps_the_stylus_vertical():
    q = solve(ARM, (0.10, 0.0, GLASS))
    assert forward(ARM, q).tilt < 1e-9


def test_fk_then_ik_round_trips_random_poses():
    rng = np.random.default_rng(1)
    done = 0
    while done < 50:
        q = rng.uniform(ARM.lower, ARM.upper)
        q[4] = 0.0
        tip = forward(ARM, q).tip
        if tip[2] < GLASS or not reachable(ARM, tip):
            continue
        again = solve(ARM, tip, current=q)
        assert np.allclose(forward(ARM, again).tip, tip, atol=1e-8)
        done += 1


@pytest.mark.parametrize(
    "target, why",
    [
        ((0.5, 0.0, GLASS), "beyond the arm's reach"),
        ((-0.12, 0.01, GLASS), "around the base"),
        ((0.0, 0.0, 0.4), "no joint angles"),
        ((0.02, 0.0, 0.02), "inside the arm's own base"),
        ((0.12, 0.0, -0.01), "below the table"),
        ((float("nan"), 0.0, 0.0), "not a finite point"),
    ],
)
def test_an_unreachable_target_raises_a_clear_error(target, why):
    with pytest.raises(UnreachableError, match=why):
        solve(ARM, target)
    assert issubclass(UnreachableError, PeriguruError)


def test_limits_are_checked_and_named():
    assert not ARM.within_limits([0, 0, 0, 0, math.radians(100)])
    assert "wrist_roll" in ARM.violations([0, 0, 0, 0, math.radians(100)])[0]
    with pytest.raises(PeriguruError, match="lower limit"):
        ArmGeometry(lower=(0.0,) * 5, upper=(0.0,) * 5)
    assert len(JOINTS) == 5


def test_the_elbow_solution_nearest_the_current_pose_is_kept():
    target = (0.13, 0.02, GLASS + 0.02)
    first = solve(ARM, target)
    assert np.allclose(solve(ARM, target, current=first), first)


def test_base_pose_round_trip():
    base = BasePose(0.12, -0.01, math.radians(178), 0.0)
    p = np.array([0.01, 0.05, 0.012])
    assert np.allclose(base.from_arm(base.to_arm(p)), p)
    assert np.allclose(base.to_arm([0.12, -0.01, 0.0]), [0, 0, 0])


def test_a_lean_can_be_asked_for_and_an_exact_one_refused_when_out_of_reach():
    target = np.array([0.14, 0.03, GLASS])
    q = solve(ARM, target, tilt=math.radians(20), exact_tilt=True)
    assert tilt_of(q) == pytest.approx(math.radians(20))
    assert np.allclose(forward(ARM, q).tip, target, atol=1e-9)
    far = np.array([0.28, 0.0, GLASS])  # reachable only leaning far out
    assert tilt_of(solve(ARM, far)) > math.radians(20)
    with pytest.raises(UnreachableError, match="leaning 0 deg"):
        solve(ARM, far, tilt=0.0, exact_tilt=True)


def test_the_lean_of_a_pose_is_between_minus_and_plus_pi():
    q = np.array([0.0, math.radians(200), math.radians(100), math.radians(90), 0.0])  # 180 - 390 deg: 150 deg
    assert tilt_of(q) == pytest.approx(math.radians(150))
    assert math.isclose(math.cos(tilt_of(q)), math.cos(math.pi - sum(q[1:4])), abs_tol=1e-12)
