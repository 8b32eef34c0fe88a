"""The arm in the physics: touches come from the stylus tip's contact with the glass, in simulation time."""

import numpy as np
import pytest
from conftest import small_settings

from periguru.rig.kinematics import UnreachableError
from periguru.sim.runtime.phone import Phone
from periguru_mujoco.rig import MujocoRig


def exact_rig(phone=None, **arm):
    """A rig whose servos do exactly as told (no repeatability error, no backlash)."""
    arm = {"repeatability_deg": 0.0, "backlash_deg": 0.0, **arm}
    return MujocoRig(phone or Phone("news"), small_settings(64, 64, **arm))


def test_a_tap_of_the_arm_opens_the_article_it_lands_on():
    rig = exact_rig()
    log = rig.tap(*rig.true_screen_to_arm(540, 1500))
    kinds = [e.kind for e in log.events]
    assert kinds[0] == "down" and kinds[-1] == "up" and kinds.count("down") == 1
    assert np.hypot(log.down_point[0] - 540, log.down_point[1] - 1500) < 5
    assert 0.1 < log.events[-1].t - log.events[0].t < 0.5  # a tap, not a long press
    assert rig.phone.screen_name == "article"
    rig.close()


def test_touches_land_where_the_kinematics_aim_across_the_screen():
    rig = exact_rig()
    for u, v in [(60, 100), (1020, 100), (540, 1170), (60, 2240), (1020, 2240)]:
        log = rig.tap(*rig.true_screen_to_arm(u, v))
        assert np.hypot(log.down_point[0] - u, log.down_point[1] - v) < 5
    rig.close()


def test_a_touch_too_light_does_not_register():
    rig = exact_rig(touch_force=3.0)  # the sprung tip presses ~0.9 N at the default depth
    log = rig.tap(*rig.true_screen_to_arm(540, 1500))
    assert log.contact and 0 < log.max_force < 3.0
    assert not log.registered and rig.phone.version == 0 and rig.phone.screen_name == "home"
    rig.close()


def test_a_long_press_holds_past_the_long_press_time():
    rig = exact_rig()
    log = rig.long_press(*rig.true_screen_to_arm(540, 1500))
    assert log.events[-1].t - log.events[0].t > 0.5
    assert any(line.startswith("long press") for line in rig.phone.log)
    rig.close()


def test_a_swipe_scrolls_the_list_without_tapping():
    rig = exact_rig()
    before = rig.phone.screenshot()
    start, end = rig.true_screen_to_arm(540, 1900), rig.true_screen_to_arm(540, 1100)
    log = rig.swipe(start, end)
    assert [e.kind for e in log.events].count("down") == 1
    assert rig.phone.screen_name == "home" and rig.phone.version > 0
    assert not any(line.startswith(("tap", "long press")) for line in rig.phone.log)
    assert np.abs(rig.phone.screenshot().astype(int) - before).mean() > 5
    rig.close()


def test_an_unreachable_point_raises_before_the_arm_moves():
    rig = exact_rig()
    before = rig.joint_angles()
    with pytest.raises(UnreachableError):
        rig.tap(0.6, 0.0)
    assert np.allclose(rig.joint_angles(), before) and rig.parked
    rig.close()
