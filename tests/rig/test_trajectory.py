"""Trajectories: hover -> descend -> press -> hold -> lift, swipes along the glass, under speed limits."""

import numpy as np
import pytest

from periguru.rig.kinematics import ArmGeometry, UnreachableError, forward, tilt_of
from periguru.rig.trajectory import Motion, Planner, move_time

ARM = ArmGeometry()
GLASS_Z, TIP = 0.012, 0.003


def planner(along_axis: bool = False):
    return Planner(ARM, GLASS_Z, TIP, Motion(along_axis=along_axis))


def park():
    return np.radians([90, -20, 60, 60, 0])


def touch_point(pose) -> np.ndarray:
    """Where the stylus's axis of this pose meets the glass (at the tip's touching height)."""
    down = (pose.tip[2] - (GLASS_Z + TIP)) / -pose.direction[2]
    return pose.tip[:2] + pose.direction[:2] * down


def on_axis_through(pose, x: float, y: float) -> bool:
    return bool(np.allclose(touch_point(pose), [x, y], atol=1e-9))


@pytest.mark.parametrize("along_axis", [False, True])
def test_a_press_hovers_descends_straight_holds_and_lifts(along_axis):
    trajectory = planner(along_axis).press(park(), 0.12, 0.0, hold=0.15, final=park())
    frames = trajectory.keyframes
    labels = [k.label for k in frames if k.label != "path"]
    assert labels == ["start", "hover", "descend", "settle", "press", "hold", "lift", "park"]
    hold = next(i for i, k in enumerate(frames) if k.label == "hold")
    assert frames[hold].t - frames[hold - 1].t == pytest.approx(0.15)
    hover, pressed = forward(ARM, frames[1].q).tip, forward(ARM, frames[hold].q).tip
    assert hover[2] == pytest.approx(GLASS_Z + TIP + 0.02)
    assert pressed[2] == pytest.approx(GLASS_Z + TIP - Motion().press_depth)
    for k in frames[1:-1]:  # every waypoint from hover to lift: over the target, or on the axis through it
        pose = forward(ARM, k.q)
        assert on_axis_through(pose, 0.12, 0.0) if along_axis else np.allclose(pose.tip[:2], [0.12, 0.0], atol=1e-9)


def test_a_leaning_stylus_presses_along_its_own_axis_at_one_lean():
    """Far out the stylus must lean; driven straight down, its sprung tip would be pushed sideways
    along the glass (the phone reads a drag), so the press follows the stylus's axis, lean unchanged."""
    target = (0.165, 0.06)
    trajectory = planner(along_axis=True).press(park(), *target, hold=0.15)
    pressing = trajectory.keyframes[1:]
    leans = {round(tilt_of(k.q), 9) for k in pressing}
    assert len(leans) == 1 and np.degrees(leans.pop()) > 5
    for k in pressing:
        assert on_axis_through(forward(ARM, k.q), *target)
    deepest = min(forward(ARM, k.q).tip[2] for k in pressing)
    assert deepest == pytest.approx(GLASS_Z + TIP - Motion().press_depth)
    straight_down = planner().press(park(), *target, hold=0.15)
    deepest_straight = min(straight_down.keyframes, key=lambda k: forward(ARM, k.q).tip[2])
    # what it replaces: straight down, the leaning axis meets the glass 1.5 mm or more beside the target
    assert np.hypot(*(touch_point(forward(ARM, deepest_straight.q)) - target)) > 0.0015


def test_where_no_single_lean_reaches_the_press_goes_straight_down_instead_of_failing():
    target = (0.285, 0.07)  # at the edge of the reach: the lean must change on the way down
    axis = planner(along_axis=True)
    assert axis.press_tilt(*target, park()) is None
    trajectory = axis.press(park(), *target, hold=0.15)
    for k in trajectory.keyframes[1:]:
        assert np.allclose(forward(ARM, k.q).tip[:2], target, atol=1e-9)


def test_no_servo_moves_faster_than_its_limit():
    trajectory = planner().swipe(park(), (0.10, -0.05), (0.13, 0.05), final=park())
    for a, b in zip(trajectory.keyframes, trajectory.keyframes[1:]):
        speed = np.abs(b.q - a.q) / max(b.t - a.t, 1e-12)
        assert np.all(speed <= np.asarray(ARM.max_speed) + 1e-9)
    assert move_time(ARM, np.zeros(5), np.radians([90, 0, 0, 0, 0])) == pytest.approx(1.0)


@pytest.mark.parametrize("along_axis", [False, True])
def test_a_swipe_stays_on_the_glass_along_its_line(along_axis):
    trajectory = planner(along_axis).swipe(park(), (0.10, -0.05), (0.13, 0.05))
    frames = trajectory.keyframes
    first = max(i for i, k in enumerate(frames) if k.label == "press")
    first = next(i for i in range(first, len(frames)) if forward(ARM, frames[i].q).tip[2] < GLASS_Z + TIP - 0.0059)
    last = next(i for i, k in enumerate(frames) if k.label == "rest")
    on_glass = frames[first : last + 1]
    assert len(on_glass) > 10
    if along_axis:
        assert len({round(tilt_of(k.q), 9) for k in frames[1:]}) == 1  # one lean from hover to lift
    for k in on_glass:
        pose = forward(ARM, k.q)
        assert pose.tip[2] == pytest.approx(GLASS_Z + TIP - Motion().press_depth)
        x, y = touch_point(pose) if along_axis else pose.tip[:2]  # on the glass on the line from p0 to p1
        assert abs((x - 0.10) * 0.10 - (y + 0.05) * 0.03) < 1e-9


def test_sampling_interpolates_between_keyframes():
    trajectory = planner().move(np.zeros(5), np.radians([45, 0, 0, 0, 0]))
    assert np.allclose(trajectory.at(trajectory.duration / 2), np.radians([22.5, 0, 0, 0, 0]))
    assert np.allclose(trajectory.at(99), trajectory.end)


@pytest.mark.parametrize("along_axis", [False, True])
def test_an_unreachable_press_fails_before_any_motion(along_axis):
    with pytest.raises(UnreachableError):
        planner(along_axis).press(park(), 0.6, 0.0, hold=0.15)
