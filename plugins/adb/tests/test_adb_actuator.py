"""The adb actuator's gestures, read back from the FAKE adb's phone (fake_adb_server.py)."""

import numpy as np
import pytest
from periguru_adb.actuator import AdbActuator
from periguru_adb.camera import AdbCamera

from periguru.actions import Back, LongPress, Scroll, Tap, Text
from periguru.geometry import Point
from periguru.screen import Screen


def shell_lines(fake):
    return [c[3] for c in fake.status()["commands"] if c[2:3] == ["shell"] and c[3].startswith("input")]


@pytest.mark.slow
def test_gestures_become_input_commands_at_the_phones_pixels(fake_adb):
    fake = fake_adb()
    actuator = AdbActuator(settle_s=0)
    half = Screen(image=None, width=540, height=1170)  # a screenshot at half size: points scale up
    assert actuator.perform(Tap(Point(100, 200)), half).ok
    assert actuator.perform(LongPress(Point(100, 200)), half).ok
    assert actuator.perform(Scroll("down"), half).ok
    assert actuator.perform(Back(), half).ok
    lines = shell_lines(fake)
    assert lines[0] == "input tap 200 400"
    assert lines[1] == "input swipe 200 400 200 400 800"
    x0, y0, x1, y1, ms = (int(v) for v in lines[2].split()[2:])
    assert x0 == x1 and y0 > y1 and ms == 400  # Scroll("down"): the finger moves up
    assert lines[3] == "input keyevent KEYCODE_BACK"


@pytest.mark.slow
def test_a_point_off_the_screen_is_refused_before_adb_is_asked(fake_adb):
    fake_adb()
    outcome = AdbActuator(settle_s=0).perform(Tap(Point(5000, 10)), Screen(image=None, width=1080, height=2340))
    assert not outcome.ok and outcome.reason == "bad_target"


@pytest.mark.slow
def test_text_the_phone_cannot_take_says_what_to_install(fake_adb):
    fake_adb()
    outcome = AdbActuator(settle_s=0).perform(Text("crème brûlée"), Screen(image=None, width=1080, height=2340))
    assert not outcome.ok and outcome.reason == "cannot_type" and "ADBKeyBoard" in outcome.feedback


@pytest.mark.slow
def test_the_camera_gives_the_phones_pixels(fake_adb):
    fake_adb()
    frame = AdbCamera().capture()
    assert frame.image.shape == (2340, 1080, 3) and frame.image.dtype == np.uint8 and frame.source == "adb:FAKE0001"
