"""Rectifier `contour` (no markers needed) on synthetic camera frames: the lit screen inside its bezel
comes back upright; a frame it cannot be sure of is refused with the reason, never a wrong screen."""

import dataclasses

import numpy as np
import pytest
from rig_vision_frames import BESIDE, EVEN, OVER, TURNED, UNEVEN, frame, screenshot

from periguru.errors import RectifyError
from periguru.rectifiers.contour import ContourRectifier
from periguru.rig.rectify_scoring import corner_errors_px, ssim
from periguru.rig.synthetic_camera import Lighting, render_frame
from periguru.screen import Frame

pytestmark = pytest.mark.slow


@pytest.mark.parametrize(
    ("pose", "top", "light"),
    [
        (OVER, "image_top", EVEN),
        (BESIDE, "image_right", UNEVEN),
        (TURNED, "image_right", EVEN),
    ],
    ids=["over", "beside-uneven", "turned"],
)
@pytest.mark.parametrize("markers", [False, True], ids=["bare", "in-case"])
def test_the_rectified_screen_is_the_screenshot(pose, top, light, markers):
    synthetic = frame(pose, light, markers=markers)
    rectifier = ContourRectifier(top=top)
    image = rectifier.rectify(Frame(synthetic.image))
    quad = rectifier.locate(synthetic.image)
    assert corner_errors_px(quad.homography, synthetic.screen_corners, quad.size).max() < 2.0
    assert ssim(image, screenshot()) >= 0.85


def test_another_app():
    synthetic = frame(BESIDE, EVEN, markers=False, app="shop")
    image = ContourRectifier(top="image_right").rectify(Frame(synthetic.image))
    assert ssim(image, screenshot("shop")) >= 0.85


def test_the_top_rule_turns_the_screen():
    upside_down = dataclasses.replace(OVER, yaw_deg=180.0)
    synthetic = frame(upside_down, EVEN, markers=False)
    image = ContourRectifier(top="image_bottom").rectify(Frame(synthetic.image))
    upright = ssim(image, screenshot())
    assert upright >= 0.85
    flipped = ContourRectifier(top="image_top").rectify(Frame(synthetic.image))
    assert ssim(flipped, screenshot()) < upright - 0.2  # the same quad, read the other way up


def test_a_phone_lying_across_the_rule_is_refused():
    with pytest.raises(RectifyError) as caught:
        ContourRectifier(top="image_top").rectify(Frame(frame(BESIDE, EVEN, markers=False).image))
    assert caught.value.reason == "orientation" and "rectifier.top" in str(caught.value)


def refusal(image, **params) -> RectifyError:
    with pytest.raises(RectifyError) as caught:
        ContourRectifier(**params).rectify(Frame(image))
    return caught.value


def test_no_phone_in_view():
    away = dataclasses.replace(OVER, shift_mm=(420.0, 0.0))
    assert refusal(frame(away, markers=False).image).reason == "no_phone"


def test_half_a_phone():
    half_out = dataclasses.replace(BESIDE, shift_mm=(0.0, -95.0))
    error = refusal(frame(half_out, markers=False).image, top="image_right")
    assert error.reason == "partial" and "edge of the" in str(error)


def test_dark_frame():
    assert refusal(frame(OVER, Lighting(exposure=0.08), markers=False).image).reason == "dark"


def test_glare_over_the_screen():
    synthetic = frame(BESIDE, Lighting(glare=(0.5, 0.5, 0.03)), markers=False)
    assert refusal(synthetic.image, top="image_right").reason == "glare"


def test_too_small_a_screen():
    far = dataclasses.replace(OVER, distance_mm=640.0)
    error = refusal(frame(far, markers=False).image, min_screen_px=200)
    assert error.reason == "too_small"


def test_a_screen_of_other_proportions_is_not_taken():
    error = refusal(frame(BESIDE, EVEN, markers=False).image, width=1080, height=1080, top="image_right")
    assert error.reason == "implausible" and "proportions" in str(error)


def test_a_dark_screen_whose_bottom_bar_meets_the_bezel_is_refused_not_cropped():
    # The dark theme's navigation bar is as dark as the bezel: the screen's bottom edge cannot be seen.
    error = refusal(frame(OVER, EVEN, markers=False, theme="dark").image)
    assert error.reason == "faint_edge" and "markers" in str(error)


def test_a_screen_that_is_off():
    black = np.zeros_like(screenshot())
    assert refusal(render_frame(black, OVER, markers=False).image).reason in {"no_phone", "dark"}
