"""The camera's sensor noise (every channel, a burst averaged) and the bezel's bleed into the rectified
screen's border, each on its own; and a soft keyboard still seen through the rig's camera."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from periguru.perception.pipeline import Perception
from periguru.plugins import get_registry
from periguru.rectifiers.bezel_bleed import bleed_px, check_bleed, without_bezel_bleed
from periguru.rectifiers.screen_quad import ScreenQuad


def blurred_screen_in_bezel() -> tuple[np.ndarray, ScreenQuad]:
    frame = np.full((300, 200, 3), 10, np.uint8)  # the dark bezel
    frame[50:250, 50:150] = 240  # the lit screen: 100 x 200 camera px
    return cv2.GaussianBlur(frame, (0, 0), 0.8), ScreenQuad(
        np.array([[50.0, 50], [150, 50], [150, 250], [50, 250]]), (216, 432)
    )


def test_the_bezels_bleed_reaches_a_few_screenshot_pixels_and_is_replaced_by_the_screen():
    frame, quad = blurred_screen_in_bezel()
    assert bleed_px(quad, 2.0) == 5  # 2 camera px x 2.16 screenshot px each
    warped = quad.warp(frame)
    assert warped[216, 0].max() < 200  # the dark frame round the screen
    clean = without_bezel_bleed(warped, quad)
    for pixel in (clean[216, 0], clean[216, -1], clean[0, 108], clean[-1, 108], clean[0, 0]):
        assert pixel.min() >= 235
    assert np.array_equal(clean[10:-10, 10:-10], warped[10:-10, 10:-10])  # the inside is untouched
    assert np.array_equal(without_bezel_bleed(warped, quad, 0), warped)


def test_a_negative_bleed_is_refused():
    with pytest.raises(ValueError, match="bezel_bleed"):
        check_bleed(-1)


@pytest.fixture
def sensor():
    pytest.importorskip("periguru_mujoco", reason="the rig plugin is not installed: bash scripts/setup.sh --mujoco")
    from periguru_mujoco.optics import Sensor
    from periguru_mujoco.settings import CameraSettings, LightSettings

    return Sensor(CameraSettings(width=160, height=120, noise=2.0, blur=0.0), LightSettings(glare_strength=0.0))


def test_the_sensor_noise_falls_on_every_channel(sensor):
    still = np.full((120, 160, 3), 128, np.uint8)
    spread = sensor.develop(still).astype(float).std(axis=(0, 1))
    assert np.all((spread > 1.6) & (spread < 2.4)), spread


def test_a_burst_of_four_halves_the_noise_and_keeps_the_picture(sensor):
    still = np.full((120, 160, 3), 128, np.uint8)
    still[40:80, 40:120] = 30
    one, four = sensor.develop(still).astype(float), sensor.develop_burst(still, 4).astype(float)
    noise_one, noise_four = (one - still).std(), (four - still).std()
    assert 0.4 * noise_one < noise_four < 0.65 * noise_one
    assert abs(float(four[50:70, 50:110].mean()) - 30) < 1
    with pytest.raises(ValueError, match="burst"):
        sensor.develop_burst(still, 0)


@pytest.mark.slow
def test_the_soft_keyboard_is_seen_through_the_rigs_camera():
    # the typing tasks need it: a strong denoiser (sigma 60) erased the keys' ~15-level steps
    pytest.importorskip("mujoco", reason="the rig needs MuJoCo: bash scripts/setup.sh --mujoco")
    pytest.importorskip("periguru_mujoco", reason="the rig plugin is not installed: bash scripts/setup.sh --mujoco")
    from periguru.rectifiers.markers import MarkersRectifier
    from periguru.sim.runtime.phone import Phone
    from periguru_mujoco.camera import burst_capture
    from periguru_mujoco.rig import MujocoRig
    from periguru_mujoco.settings import RigSettings

    phone = Phone("chirp", start="compose")
    field = next(n for n in phone.nodes() if n.vins == "EditText" and n.on_tap)
    phone.tap(field.bounds.center.x, field.bounds.center.y)
    assert phone.keyboard_visible
    rig = MujocoRig(phone, RigSettings())
    try:
        frame = burst_capture(rig)
    finally:
        rig.close()
    registry = get_registry()
    names = {"detector": "uied", "ocr": "rapidocr", "icon_labeller": "none", "clusterer": "dbscan", "sorter": "xycut"}
    perception = Perception(*(registry.create(stage, {"name": name}) for stage, name in names.items()))
    screen = perception.perceive(MarkersRectifier().rectify(frame))
    keyboards = [e for e in screen.walk() if e.cls == "Keyboard"]
    assert len(keyboards) == 1
    assert keyboards[0].box.y0 > phone.height / 2
