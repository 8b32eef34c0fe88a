"""The scores the rig benchmark reports: SSIM and corner error behave as their definitions say."""

import cv2
import numpy as np
import pytest

from periguru.rig.rectify_scoring import corner_errors_px, measure_synthetic, ssim, top_of
from periguru.rig.synthetic_camera import CameraPose, Lighting


def test_ssim_of_an_image_with_itself_is_one_and_falls_with_damage():
    rng = np.random.default_rng(0)
    checks = ((np.arange(120)[:, None] // 8 + np.arange(80)[None, :] // 8) % 2 * 200 + 20).astype(np.uint8)
    image = cv2.GaussianBlur(np.repeat(checks[:, :, None], 3, axis=2), (0, 0), 1.0)
    assert ssim(image, image) == pytest.approx(1.0)
    noisy = np.clip(image + rng.normal(0, 40, image.shape), 0, 255).astype(np.uint8)
    assert 0.2 < ssim(noisy, image) < 0.95
    assert ssim(255 - image, image) < 0.0
    with pytest.raises(ValueError):
        ssim(image, image[:60])


def test_corner_error_is_zero_for_the_true_homography_and_measures_a_shift():
    size = (1080, 2340)
    corners = np.array([[100, 50], [400, 60], [410, 700], [90, 690]], np.float64)
    target = np.array([[0, 0], [1080, 0], [1080, 2340], [0, 2340]], np.float32)
    homography = cv2.getPerspectiveTransform(corners.astype(np.float32), target)
    assert corner_errors_px(homography, corners, size).max() < 1e-6
    shifted = corners + (0.5, 0.0)
    errors = corner_errors_px(homography, shifted, size)
    assert np.all(errors > 1.0) and np.all(errors < 3.0)


def test_top_of_follows_the_phones_turn():
    assert top_of(CameraPose(yaw_deg=0)) == "image_top"
    assert top_of(CameraPose(yaw_deg=90)) == "image_right"
    assert top_of(CameraPose(yaw_deg=-88)) == "image_left"
    assert top_of(CameraPose(yaw_deg=181)) == "image_bottom"


@pytest.mark.slow
def test_measure_synthetic_reports_what_the_benchmark_prints():
    pose = CameraPose(distance_mm=205, tilt_deg=28, yaw_deg=90)
    result = measure_synthetic("markers", poses=(pose,), lights=(Lighting(),), screens=(("news", "light"),))
    assert result["rectify_frames"] == 1 and result["rectify_refused"] == 0
    assert result["rectify_corner_error_px_p95"] < 1.5 and result["rectify_ssim_p50"] >= 0.9
    contour = measure_synthetic("contour", poses=(pose,), lights=(Lighting(),), screens=(("news", "light"),))
    assert contour["rectify_corner_error_px_p95"] < 2.0
    with pytest.raises(ValueError):
        measure_synthetic("identity", poses=(pose,), lights=(Lighting(),), screens=(("news", "light"),))
