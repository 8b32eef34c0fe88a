"""uied tells a camera's rectified frame from a screenshot (edges spread by the lens, grain on every flat
surface) and flattens the grain before it looks for edges, so that a button's plain face seen through
the camera is not taken for a picture's shading; a screenshot's work copy stays exactly as it was."""

import os

import cv2
import numpy as np
import pytest

from periguru.evaluation.scoring import match, truths_from_nodes
from periguru.perception.uied import UiedDetector
from periguru.perception.uied.edges import (
    camera_frame,
    edge_spread,
    grain_share,
    steepened,
    step_map,
    without_grain,
    work_copy,
)

os.environ.setdefault("MUJOCO_GL", "egl")


def page_with_a_button(noise: float, blur: float, seed: int = 0) -> np.ndarray:
    """A light page holding a darker button, with a camera's blur and grain (or none)."""
    page = np.full((2340, 1080, 3), 236.0)
    page[600:700, 200:880] = 120.0
    if blur:
        page = cv2.GaussianBlur(page, (0, 0), blur)
    page += np.random.default_rng(seed).normal(0, noise, page.shape)
    return np.clip(np.round(page), 0, 255).astype(np.uint8)


def test_a_crisp_grain_free_page_is_no_camera_frame_and_its_work_copy_is_a_plain_resize():
    image = page_with_a_button(noise=0, blur=0)
    small, scale = work_copy(image, 540)
    assert scale == 2.0
    assert np.array_equal(small, cv2.resize(image, (540, 1170), interpolation=cv2.INTER_AREA))
    assert edge_spread(image) > 0.9 and not camera_frame(image, small)


def test_grain_without_a_lens_blur_is_no_camera_frame():
    image = page_with_a_button(noise=1.5, blur=0)  # a noisy picture with crisp edges: no lens
    assert not camera_frame(image, work_copy(image, 540, 0)[0])


def test_a_blurred_grainy_page_is_a_camera_frame_and_loses_its_grain_but_not_its_edges():
    image = page_with_a_button(noise=1.5, blur=1.5)
    raw = work_copy(image, 540, 0)[0]
    assert edge_spread(image) < 0.55 and grain_share(raw) >= 0.6 and camera_frame(image, raw)
    flat = without_grain(raw, 5)
    page, face = flat[100:250, 50:500], flat[310:340, 110:430]
    assert np.ptp(page) == 0 and np.ptp(face) == 0  # each surface one colour again
    assert np.array_equal(step_map(flat)[295:355, 95:445] >= 10, step_map(raw)[295:355, 95:445] >= 10)


def test_steepening_a_blurred_edge_draws_no_halo_beside_it():
    image = page_with_a_button(noise=0, blur=1.5)
    small = work_copy(image, 540, 0)[0]
    steep = steepened(small)
    row, steep_row = small[325, 90:110, 0].astype(int), steep[325, 90:110, 0].astype(int)
    assert np.abs(np.diff(steep_row)).max() > np.abs(np.diff(row)).max()  # the edge is steeper
    assert steep_row.min() >= row.min() and steep_row.max() <= row.max()  # and nothing overshoots


@pytest.fixture(scope="module")
def headlines_through_the_rig():
    pytest.importorskip("mujoco", reason="the rig needs MuJoCo: bash scripts/setup.sh --mujoco")
    pytest.importorskip("periguru_mujoco", reason="the rig plugin is not installed: bash scripts/setup.sh --mujoco")
    from periguru.rectifiers.markers import MarkersRectifier
    from periguru.sim.runtime.phone import Phone
    from periguru_mujoco.camera import burst_capture
    from periguru_mujoco.rig import MujocoRig
    from periguru_mujoco.settings import RigSettings

    phone = Phone("headlines", theme="sunset")  # chips: flat rounded buttons holding a label
    rig = MujocoRig(phone, RigSettings())
    try:
        rectified = MarkersRectifier().rectify(burst_capture(rig))
    finally:
        rig.close()
    truths, _ = truths_from_nodes(phone.hierarchy(), (phone.width, phone.height))
    return rectified, phone.screenshot(), truths


@pytest.mark.slow
def test_the_rigs_rectified_frame_is_a_camera_frame_and_its_screenshot_is_not(headlines_through_the_rig):
    rectified, screenshot, _ = headlines_through_the_rig
    assert camera_frame(rectified, work_copy(rectified, 540, 0)[0])
    assert not camera_frame(screenshot, work_copy(screenshot, 540, 0)[0])


@pytest.mark.slow
def test_buttons_seen_through_the_camera_are_buttons_not_pictures(headlines_through_the_rig):
    rectified, _, truths = headlines_through_the_rig
    buttons = [t.box for t in truths if t.cls == "TextButton"]
    assert len(buttons) >= 5
    found = UiedDetector().detect(rectified)
    named = {cls: [e.box for e in found if e.cls == cls] for cls in ("TextButton", "Image")}
    as_buttons = len(match(buttons, named["TextButton"], 0.5))
    as_pictures = len(match(buttons, named["Image"], 0.5))
    assert as_buttons >= len(buttons) - 2 and as_pictures <= 2, (as_buttons, as_pictures)
