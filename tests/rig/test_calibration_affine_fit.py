"""The calibration's affine fit: exact for an affine map, steadier than a homography beyond the grid."""

import numpy as np
import pytest

from periguru.rig.calibration import CalibrationError, fit_homography


def arm_of(points):
    angle, scale = np.radians(1.5), 1e-3 * 71 / 1080  # a base turned 1.5 degrees; pixels to metres
    rotation = scale * np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    return points @ rotation.T + [0.12, -0.03]


def grid():
    us, vs = np.linspace(216, 864, 5), np.linspace(281, 2059, 5)
    return np.array([(u, v) for v in vs for u in us])


def test_the_affine_fit_is_exact_for_an_affine_map_and_has_no_perspective_terms():
    screen = grid()
    homography, residuals = fit_homography(screen, arm_of(screen), "affine")
    assert np.allclose(homography[2], [0, 0, 1])
    assert residuals.max() < 1e-6
    corner = np.array([[20.0, 60.0]])
    mapped = homography @ [20.0, 60.0, 1.0]
    assert np.allclose(mapped[:2], arm_of(corner)[0], atol=1e-9)


def test_with_noisy_taps_the_affine_fit_errs_less_than_a_homography_at_the_screen_edges():
    rng = np.random.default_rng(0)
    edges = np.array([(u, v) for u in (20.0, 1060.0) for v in (60.0, 1170.0, 2280.0)])
    worst = {"homography": [], "affine": []}
    for _ in range(20):
        screen = grid()
        arm = arm_of(screen) + rng.normal(0, 0.0008, (len(screen), 2))  # taps land within ~1 mm
        for model in worst:
            homography, _ = fit_homography(screen, arm, model)
            mapped = np.c_[edges, np.ones(len(edges))] @ homography.T
            errors = np.linalg.norm(mapped[:, :2] / mapped[:, 2:] - arm_of(edges), axis=1)
            worst[model].append(errors.max())
    assert np.mean(worst["affine"]) < np.mean(worst["homography"])


def test_an_unknown_model_is_refused():
    with pytest.raises(CalibrationError, match="affine"):
        fit_homography(grid(), arm_of(grid()), "spline")
