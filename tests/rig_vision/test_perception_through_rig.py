"""Perception through the camera: a real MuJoCo frame of the rig, rectified, finds about the elements
the screenshot gives; and the two pieces that make it so — the rectifiers' denoising before the warp
and uied's rejection of specks (noise, texture) — each on its own."""

import os

import numpy as np
import pytest

from periguru.evaluation.scoring import score_screen, summary, truths_from_nodes
from periguru.geometry import Point
from periguru.perception.pipeline import Perception
from periguru.perception.uied import UiedDetector
from periguru.plugins import get_registry
from periguru.rectifiers.denoise import check_denoise, warp_denoised
from periguru.rectifiers.screen_quad import ScreenQuad

os.environ.setdefault("MUJOCO_GL", "egl")


def default_perception() -> Perception:
    registry = get_registry()
    names = {"detector": "uied", "ocr": "rapidocr", "icon_labeller": "none", "clusterer": "dbscan", "sorter": "xycut"}
    return Perception(*(registry.create(stage, {"name": name}) for stage, name in names.items()))


def flat_screen(noise: float, seed: int = 0) -> np.ndarray:
    """A light page at a work copy's size, with a camera's grain on it."""
    rng = np.random.default_rng(seed)
    page = np.full((1170, 540, 3), 235.0)
    page += rng.normal(0, noise, page.shape[:2])[..., None] + rng.normal(0, noise / 2, page.shape)
    return np.clip(page, 0, 255).astype(np.uint8)


def test_uied_boxes_no_grain_of_noise_as_an_icon():
    # grain of a 2-level sensor noise at the work copy's own pixels (without the speck rule: 31 Icons);
    # stronger white grain (3-4 levels) still leaves clumps the rule does not catch: denoise first
    assert UiedDetector().detect(flat_screen(noise=2.0)) == []


def test_uied_still_finds_a_small_dark_glyph_on_the_grain():
    image = flat_screen(noise=2.0)
    image[600:612, 270:282] = 40  # a 12 px square of ink: 2% of the width, far above the grain
    found = UiedDetector().detect(image)
    assert [e.cls for e in found] == ["Icon"]
    assert found[0].box.contains(Point(276, 606))


def test_denoise_is_one_of_the_named_filters():
    assert check_denoise("bilateral") == "bilateral"
    with pytest.raises(ValueError, match="bilateral"):
        check_denoise("wiener")


@pytest.mark.parametrize("how", ["bilateral", "nl_means"])
def test_denoising_filters_only_the_screen_and_keeps_its_edges(how):
    rng = np.random.default_rng(1)
    frame = np.full((300, 400, 3), 200, np.uint8)
    frame[100:200, 150:250] = 30  # a dark block on the screen
    noisy = np.clip(frame + rng.normal(0, 2.5, frame.shape), 0, 255).astype(np.uint8)  # about the rig's sensor
    quad = ScreenQuad(np.array([[50.0, 50], [350, 50], [350, 250], [50, 250]]), (300, 200))
    plain, cleaned = warp_denoised(noisy, quad, "none"), warp_denoised(noisy, quad, how)
    truth = quad.warp(frame).astype(float)
    assert np.abs(cleaned - truth).std() < 0.7 * np.abs(plain - truth).std()
    assert abs(float(cleaned[100, 110:190].mean()) - 30) < 8  # the block is still dark, not smeared
    assert abs(float(cleaned[20, 20:80].mean()) - 200) < 4


@pytest.fixture(scope="module")
def news_through_the_rig():
    pytest.importorskip("mujoco", reason="the rig needs MuJoCo: bash scripts/setup.sh --mujoco")
    pytest.importorskip("periguru_mujoco", reason="the rig plugin is not installed: bash scripts/setup.sh --mujoco")
    from periguru.sim.runtime.phone import Phone
    from periguru_mujoco.rig import MujocoRig
    from periguru_mujoco.settings import RigSettings

    phone = Phone("news")
    rig = MujocoRig(phone, RigSettings())  # the rig's default 1920x1080 camera: perception needs its pixels
    try:
        frame = rig.capture()
    finally:
        rig.close()
    truths, items = truths_from_nodes(phone.hierarchy(), (phone.width, phone.height))
    return frame, phone.screenshot(), truths, items


@pytest.mark.slow
def test_a_rectified_rig_frame_is_perceived_about_as_the_screenshot(news_through_the_rig):
    from periguru.rectifiers.markers import MarkersRectifier

    frame, screenshot, truths, items = news_through_the_rig
    perceive = default_perception().perceive
    shot = score_screen(perceive(screenshot), truths, items)
    camera = score_screen(perceive(MarkersRectifier().rectify(frame)), truths, items)
    shot_f1, camera_f1 = summary([shot])["element_f1_50"], summary([camera])["element_f1_50"]
    assert shot_f1 >= 0.8
    assert camera_f1 >= shot_f1 - 0.12, (camera.missed, camera.spurious)
    assert abs(camera.predictions - shot.predictions) <= 0.25 * shot.predictions


@pytest.mark.slow
def test_denoising_before_the_warp_leaves_fewer_spurious_elements(news_through_the_rig):
    from periguru.rectifiers.markers import MarkersRectifier

    frame, _, truths, items = news_through_the_rig
    perceive = default_perception().perceive
    raw = score_screen(perceive(MarkersRectifier(denoise="none").rectify(frame)), truths, items)
    cleaned = score_screen(perceive(MarkersRectifier(denoise="bilateral").rectify(frame)), truths, items)
    assert len(cleaned.spurious) <= len(raw.spurious)
    assert summary([cleaned])["element_f1_50"] >= summary([raw])["element_f1_50"]
