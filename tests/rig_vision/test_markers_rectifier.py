"""Rectifier `markers` on synthetic camera frames: the screen comes back where it belongs, and bad
frames are refused with the reason."""

import dataclasses

import cv2
import numpy as np
import pytest
from rig_vision_frames import BESIDE, OVER, TURNED, UNEVEN, frame, screenshot

from periguru.errors import PeriguruError, RectifyError
from periguru.plugins import get_registry
from periguru.rectifiers.markers import MarkersRectifier
from periguru.rig.phone_case import Marker, PhoneCase
from periguru.rig.rectify_scoring import corner_errors_px, ssim
from periguru.rig.synthetic_camera import Lighting
from periguru.screen import Frame

pytestmark = pytest.mark.slow


def rectified(synthetic, **params):
    rectifier = MarkersRectifier(**params)
    image = rectifier.rectify(Frame(synthetic.image))
    quad = rectifier.locate(synthetic.image)
    return image, corner_errors_px(quad.homography, synthetic.screen_corners, quad.size)


@pytest.mark.parametrize(
    ("pose", "light", "min_ssim"),
    [
        (BESIDE, Lighting(), 0.9),
        (TURNED, UNEVEN, 0.85),
        (OVER, Lighting(), 0.85),
    ],
    ids=["beside", "turned-uneven", "over"],
)
@pytest.mark.parametrize("theme", ["light", "dark"])
def test_the_rectified_screen_is_the_screenshot(pose, light, min_ssim, theme):
    image, errors = rectified(frame(pose, light, theme=theme))
    assert image.shape == (2340, 1080, 3) and image.dtype == np.uint8
    assert errors.max() < 1.5, errors
    assert ssim(image, screenshot(theme=theme)) >= min_ssim


def test_three_markers_are_enough():
    synthetic = frame(BESIDE)
    covered = dataclasses.replace(synthetic, image=cover_marker(synthetic.image.copy(), synthetic, 2))
    _, errors = rectified(covered)
    assert errors.max() < 2.0, errors


def test_two_markers_are_not():
    synthetic = frame(BESIDE)
    image = cover_marker(cover_marker(synthetic.image.copy(), synthetic, 2), synthetic, 3)
    error = reason_of(image)
    assert error.reason == "partial" and "2 (bottom-right), 3 (bottom-left) missing" in str(error)


def cover_marker(image, synthetic, marker_id):
    """Paint over one marker (where the true homography puts it) with grey: a finger on the case."""
    case = PhoneCase()
    marker = next(m for m in case.markers if m.id == marker_id)
    sx, sy = 1080 / case.screen_width_mm, 2340 / case.screen_height_mm
    corners_px = np.array(case.marker_corners_mm(marker)) * (sx, sy)
    outline = cv2.perspectiveTransform(corners_px[None], synthetic.screen_homography)[0]
    centre = outline.mean(axis=0)
    grown = centre + 1.4 * (outline - centre)
    cv2.fillConvexPoly(image, np.round(grown).astype(np.int32), (128, 120, 110))
    return image


def test_a_smaller_output_size_scales_the_screen():
    synthetic = frame(BESIDE)
    rectifier = MarkersRectifier(width=540, height=1170)
    image = rectifier.rectify(Frame(synthetic.image))
    assert image.shape == (1170, 540, 3)
    quad = rectifier.locate(synthetic.image)
    assert corner_errors_px(quad.homography, synthetic.screen_corners, quad.size).max() < 1.0


@pytest.mark.parametrize("light", ["none", "gain", "flat_field", "unsharp", "all"])
def test_every_light_correction_gives_a_screen(light):
    image = MarkersRectifier(light=light).rectify(Frame(frame(BESIDE, UNEVEN).image))
    assert ssim(image, screenshot()) >= 0.8


def reason_of(synthetic_image, **params) -> RectifyError:
    with pytest.raises(RectifyError) as caught:
        MarkersRectifier(**params).rectify(Frame(synthetic_image))
    assert isinstance(caught.value, PeriguruError)
    return caught.value


def test_no_phone_in_view():
    away = dataclasses.replace(OVER, shift_mm=(420.0, 0.0))
    error = reason_of(frame(away).image)
    assert error.reason == "no_phone" and "markers" in str(error) and "contour" in str(error)


def test_half_a_phone():
    lower_half_out = dataclasses.replace(BESIDE, shift_mm=(0.0, -95.0))
    error = reason_of(frame(lower_half_out).image)
    assert error.reason == "partial" and "missing" in str(error) and error.retry


def test_dark_frame():
    error = reason_of(frame(OVER, Lighting(exposure=0.08)).image)
    assert error.reason == "dark" and "exposure" in str(error)


def test_a_screen_that_is_off():
    black = np.zeros_like(screenshot())
    from periguru.rig.synthetic_camera import render_frame

    error = reason_of(render_frame(black, BESIDE).image)
    assert error.reason == "dark" and "asleep" in str(error)


def test_glare_over_the_screen():
    synthetic = frame(BESIDE, Lighting(glare=(0.5, 0.5, 0.03)))
    error = reason_of(synthetic.image)
    assert error.reason == "glare" and "%" in str(error)


def test_a_small_glint_is_tolerated():
    synthetic = frame(BESIDE, Lighting(glare=(0.5, 0.5, 0.003)))
    image, errors = rectified(synthetic)
    assert errors.max() < 1.5


def test_too_small_a_screen():
    far = dataclasses.replace(OVER, distance_mm=640.0)
    error = reason_of(frame(far).image, min_screen_px=200)
    assert error.reason == "too_small" and "closer" in str(error)


def test_markers_that_disagree_are_an_implausible_fit():
    # A case whose printed layout is not the one the rectifier expects: markers 1 and 3 swapped.
    real = PhoneCase()
    swapped = tuple(Marker({1: 3, 3: 1}.get(m.id, m.id), m.x_mm, m.y_mm) for m in real.markers)
    from periguru.rig.synthetic_camera import render_frame

    synthetic = render_frame(screenshot(), BESIDE, case=PhoneCase(markers=swapped))
    error = reason_of(synthetic.image)
    assert error.reason == "implausible"


def test_the_registry_builds_it_from_config():
    rectifier = get_registry().create("rectifier", {"name": "markers", "light": "flat_field", "min_markers": 4})
    assert isinstance(rectifier, MarkersRectifier) and rectifier.min_markers == 4
    with pytest.raises(PeriguruError, match="light must be one of"):
        get_registry().create("rectifier", {"name": "markers", "light": "sepia"})
