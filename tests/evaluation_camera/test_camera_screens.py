"""The camera test set: screens shown on the MuJoCo rig, captured, rectified and kept with their
truth in a folder, made once and read back, never mixed with a set made otherwise."""

import os

import numpy as np
import pytest

from periguru.errors import RectifyError
from periguru.evaluation.camera_screens import (
    CameraScreen,
    CameraSetError,
    cached_screens,
    capture_screens,
    read_set,
)
from periguru.evaluation.scoring import Truth
from periguru.evaluation.widget_truths import widget_truths
from periguru.geometry import Box

os.environ.setdefault("MUJOCO_GL", "egl")
SETTINGS = {"rig": {"camera": {"width": 960, "height": 540}}, "seed": 0}


def picture(seed: int) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (40, 20, 3), dtype=np.uint8)


def made_by_hand(skip: int):
    screens = [
        CameraScreen("a/home/rose", picture(0), [Truth("Text", Box(1, 2, 10, 8), "Hello", rank=0)]),
        CameraScreen("b/home/slate", None, [Truth("Icon", Box(3, 3, 9, 9), rank=0)], refused="no_phone: no marker"),
        CameraScreen("c/home/sunset", picture(2), []),
    ]
    yield from screens[skip:]


def never_called(skip: int):
    raise AssertionError(f"the set was made again from screen {skip}")


def test_a_set_is_written_once_and_read_back_the_same(tmp_path):
    made = cached_screens(tmp_path, SETTINGS, 3, made_by_hand)
    again = cached_screens(tmp_path, SETTINGS, 3, never_called)
    assert [s.name for s in again] == ["a/home/rose", "b/home/slate", "c/home/sunset"]
    assert np.array_equal(again[0].image, made[0].image) and again[0].truths == made[0].truths
    assert again[1].image is None and again[1].refused.startswith("no_phone") and again[1].truths[0].cls == "Icon"
    assert sorted(p.name for p in tmp_path.glob("*.png")) == ["000.png", "002.png"]


def test_a_bigger_set_makes_only_the_screens_it_lacks(tmp_path):
    cached_screens(tmp_path, SETTINGS, 1, made_by_hand)
    skipped = []

    def rest(skip: int):
        skipped.append(skip)
        return made_by_hand(skip)

    grown = cached_screens(tmp_path, SETTINGS, 3, rest)
    assert skipped == [1] and [s.name for s in grown] == ["a/home/rose", "b/home/slate", "c/home/sunset"]
    assert [s.name for s in cached_screens(tmp_path, SETTINGS, 2, never_called)] == ["a/home/rose", "b/home/slate"]


def test_a_set_made_otherwise_is_refused_naming_what_changed(tmp_path):
    cached_screens(tmp_path, SETTINGS, 1, made_by_hand)
    other = {"rig": {"camera": {"width": 1920, "height": 540}}, "seed": 0}
    with pytest.raises(CameraSetError, match=r"rig\.camera\.width: made with 960, asked for 1920"):
        cached_screens(tmp_path, other, 1, never_called)


def test_a_folder_without_a_set_says_so(tmp_path):
    with pytest.raises(CameraSetError, match="no camera test set"):
        read_set(tmp_path)


class FakeRefusingRectifier:
    """A fake rectifier that refuses every frame (as the markers one does when it sees no phone)."""

    def rectify(self, frame):
        raise RectifyError("no marker in view", reason="no_phone")


def rig_for(phone):
    from periguru_mujoco.rig import MujocoRig
    from periguru_mujoco.settings import RigSettings

    return MujocoRig(phone, RigSettings.from_dict({"camera": {"width": 960, "height": 540}}), seed=0)


def two_screens():
    from periguru.sim.runtime.phone import Phone

    for app in ("news", "shop"):
        yield f"{app}/rose", Phone(app, theme="rose", size=(1080, 2340), seed=0)


@pytest.mark.slow
def test_real_frames_of_the_rig_are_rectified_to_the_screenshot_with_its_truth(tmp_path):
    pytest.importorskip("periguru_mujoco")
    from periguru.rectifiers.markers import MarkersRectifier
    from periguru.rig.rectify_scoring import ssim

    phones = dict(two_screens())
    made = cached_screens(
        tmp_path,
        SETTINGS,
        2,
        lambda skip: capture_screens(list(phones.items())[skip:], rig_for, MarkersRectifier(1080, 2340), widget_truths),
    )
    assert [s.name for s in made] == ["news/rose", "shop/rose"] and not any(s.refused for s in made)
    news, shop = read_set(tmp_path, SETTINGS)
    for screen, other in ((news, shop), (shop, news)):
        phone = phones[screen.name]
        assert screen.image.shape == (2340, 1080, 3)
        same, different = ssim(screen.image, phone.screenshot()), ssim(screen.image, phones[other.name].screenshot())
        assert same > 0.5 and same > different + 0.1  # the screen it showed, blurred by the camera
        assert screen.truths == widget_truths(phone) and len(screen.truths) > 10


@pytest.mark.slow
def test_a_refused_frame_is_kept_with_its_reason_and_truth():
    pytest.importorskip("periguru_mujoco")
    (screen,) = capture_screens(list(two_screens())[:1], rig_for, FakeRefusingRectifier(), widget_truths)
    assert screen.image is None and "no marker" in screen.refused and screen.truths
