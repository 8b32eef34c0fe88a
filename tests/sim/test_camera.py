"""The `screenshot` camera hands over the phone's own pixels."""

import numpy as np
import pytest

from periguru.errors import PluginError
from periguru.plugins import get_registry
from periguru.session import Session
from periguru.sim.runtime.phone import Phone


def test_the_camera_returns_the_phones_screenshot():
    phone = Phone("shop", theme="forest-dark")
    camera = get_registry().create("camera", {"name": "screenshot"}, Session(run_dir=".", phone=phone))
    frame = camera.capture()
    assert frame.source == "screenshot"
    assert np.array_equal(frame.image, phone.screenshot())
    frame.image[:] = 0
    assert phone.screenshot().any(), "the camera's frame must be a copy"


def test_without_a_phone_it_says_what_to_do():
    with pytest.raises(PluginError, match="needs the simulated phone"):
        get_registry().create("camera", {"name": "screenshot"}, Session(run_dir="."))
