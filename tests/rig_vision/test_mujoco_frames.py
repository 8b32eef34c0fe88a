"""Both rectifiers on real MuJoCo camera frames of the rig (periguru-mujoco), at a small resolution:
the screen comes back where the scene put it, and bad frames (dark, glare, half a phone, no phone)
are refused with the reason."""

import math
import os

import numpy as np
import pytest

os.environ.setdefault("MUJOCO_GL", "egl")
mujoco = pytest.importorskip("mujoco", reason="the rig needs MuJoCo: bash scripts/setup.sh --mujoco")
pytest.importorskip("periguru_mujoco", reason="the rig plugin is not installed: bash scripts/setup.sh --mujoco")

from periguru.errors import RectifyError  # noqa: E402
from periguru.rectifiers.contour import ContourRectifier  # noqa: E402
from periguru.rectifiers.markers import MarkersRectifier  # noqa: E402
from periguru.rig.rectify_scoring import corner_errors_px, ssim  # noqa: E402
from periguru.sim.runtime.phone import Phone  # noqa: E402
from periguru_mujoco.rig import MujocoRig  # noqa: E402
from periguru_mujoco.settings import RigSettings  # noqa: E402

pytestmark = pytest.mark.slow
WIDTH, HEIGHT = 960, 540
TOP = "image_left"  # the rig's default camera stands beside the phone: its top is at the image's left


def rig_with(**changes) -> MujocoRig:
    settings = RigSettings()
    settings.camera.width, settings.camera.height = WIDTH, HEIGHT
    for dotted, value in changes.items():
        part, name = dotted.split("__")
        setattr(getattr(settings, part), name, value)
    return MujocoRig(Phone("news"), settings)


def true_corners(rig) -> np.ndarray:
    """The glass's corners projected through the MuJoCo camera, in pixel-centre coordinates."""
    mujoco.mj_forward(rig.model, rig.data)
    cam = rig.camera_id
    focal = (HEIGHT / 2) / math.tan(math.radians(float(rig.model.cam_fovy[cam])) / 2)
    position, rotation = np.array(rig.data.cam_xpos[cam]), np.array(rig.data.cam_xmat[cam]).reshape(3, 3)
    corners = []
    for u, v in ((0, 0), (rig.phone.width, 0), (rig.phone.width, rig.phone.height), (0, rig.phone.height)):
        x, y, z = rotation.T @ (rig.screen_to_world(u, v) - position)
        corners.append((WIDTH / 2 + focal * x / -z - 0.5, HEIGHT / 2 - focal * y / -z - 0.5))
    return np.array(corners)


@pytest.fixture(scope="module")
def default_rig():
    rig = rig_with()
    yield rig
    rig.close()


@pytest.mark.parametrize("rectifier", [MarkersRectifier(), ContourRectifier(top=TOP)], ids=["markers", "contour"])
def test_the_rig_camera_frame_rectifies_to_the_screenshot(default_rig, rectifier):
    frame = default_rig.capture()
    image = rectifier.rectify(frame)
    quad = rectifier.locate(frame.image)
    assert corner_errors_px(quad.homography, true_corners(default_rig), quad.size).max() < 4.0
    assert ssim(image, default_rig.phone.screenshot()) >= 0.8


@pytest.mark.parametrize(
    ("changes", "reasons"),
    [
        ({"camera__exposure_ev": -7.0}, {"dark"}),
        ({"light__glare_at": [0.5, 0.5], "light__glare_radius": 0.12, "light__glare_strength": 1.0}, {"glare"}),
        ({"camera__look_at": [0.0, -0.09, 0.012]}, {"partial"}),
        ({"camera__look_at": [0.0, -0.25, 0.012]}, {"no_phone"}),
    ],
    ids=["dark", "glare", "half", "none"],
)
@pytest.mark.parametrize("name", ["markers", "contour"])
def test_bad_rig_frames_are_refused(changes, reasons, name):
    rig = rig_with(**changes)
    try:
        frame = rig.capture()
    finally:
        rig.close()
    rectifier = MarkersRectifier() if name == "markers" else ContourRectifier(top=TOP)
    with pytest.raises(RectifyError) as caught:
        rectifier.rectify(frame)
    assert caught.value.reason in reasons, str(caught.value)
