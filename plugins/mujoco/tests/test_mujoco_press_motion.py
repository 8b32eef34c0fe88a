"""The press motion with the arm's default imperfections (servos +-1 deg, 0.5 deg backlash): a tap stays a
tap everywhere on the screen, even where the stylus must lean far out (the keyboard's left-edge keys)."""

import math

import numpy as np
import pytest
from conftest import small_settings

from periguru.rig.trajectory import Keyframe, Trajectory
from periguru.sim.layout.chrome import NAV_BAR_DP
from periguru.sim.runtime.gestures import TAP_SLOP_DP
from periguru.sim.runtime.keyboard import keyboard_height, keyboard_keys
from periguru.sim.runtime.phone import Phone
from periguru_mujoco.rig import MujocoRig
from periguru_mujoco.servos import ServoErrors


def left_edge_keys(phone: Phone) -> list[tuple[float, float]]:
    top = phone.height - round(NAV_BAR_DP * phone.dp) - keyboard_height(phone.dp)
    keys = keyboard_keys(phone.width, top, phone.dp) + keyboard_keys(phone.width, top, phone.dp, page="symbols")
    return [
        ((k.box.x0 + k.box.x1) / 2, (k.box.y0 + k.box.y1) / 2)
        for k in keys
        if k.code in ("shift", "symbols", "letters", "q", "a")
    ]


def farthest_slide(log) -> float:
    x0, y0 = log.down_point
    return max(math.hypot(e.x - x0, e.y - y0) for e in log.events)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_left_edge_keys_are_tapped_not_dragged_with_default_servos(seed):
    phone = Phone("news")
    rig = MujocoRig(phone, small_settings(64, 64), seed=seed)
    assert rig.settings.arm.repeatability_deg == 1.0 and rig.settings.arm.backlash_deg == 0.5
    slop = TAP_SLOP_DP * phone.dp
    for u, v in left_edge_keys(phone) * 2:
        log = rig.tap(*rig.true_screen_to_arm(u, v))
        assert log.registered
        assert farthest_slide(log) < slop * 0.75, (u, v, farthest_slide(log))
    rig.close()


def test_a_servo_that_turns_around_stands_still_until_its_backlash_is_taken_up():
    band = 0.5
    servos = ServoErrors(1, repeatability_deg=0.0, backlash_deg=band)

    def play(*angles_deg):
        frames = [Keyframe(float(i), np.radians([a])) for i, a in enumerate(angles_deg)]
        return [math.degrees(k.q[0]) for k in servos.perturb(Trajectory(frames)).keyframes]

    assert play(0, 10) == pytest.approx([0, 10 - band / 2])  # trails the command on the side it came from
    assert play(10, 9.8) == pytest.approx([10 - band / 2] * 2)  # back by less than the band: the shaft stays
    assert play(9.8, 9.0) == pytest.approx([10 - band / 2, 9 + band / 2])  # then follows, trailing on the other side
    assert play(9.0, 9.4, 9.0) == pytest.approx([9 + band / 2] * 3)  # jitter inside the band never moves it
