"""`+rig=mujoco` picks the camera, the rectifier and the actuator together and carries the rig's own
parameters to the session; the camera and the actuator share one rig."""

import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from periguru.errors import PeriguruError
from periguru.plugins import get_registry
from periguru.session import Session
from periguru.sim.runtime.phone import Phone
from periguru_mujoco.rig import MujocoRig, rig_of
from periguru_mujoco.settings import RigSettings


def test_plus_rig_mujoco_sets_camera_rectifier_actuator_and_the_rig_section():
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=["+rig=mujoco", "rig.camera.width=320", "rig.camera.height=180"])
    assert (cfg.camera.name, cfg.rectifier.name, cfg.actuator.name) == ("mujoco", "markers", "mujoco")
    settings = RigSettings.from_dict(OmegaConf.to_container(cfg.rig, resolve=True))
    assert (settings.camera.width, settings.camera.height) == (320, 180)
    assert settings.arm.base_offset == [0.004, -0.003, 1.5]


def test_an_unknown_rig_setting_is_named():
    with pytest.raises(PeriguruError, match="rig.arm has no setting wobble"):
        RigSettings.from_dict({"arm": {"wobble": 1}})


def test_the_camera_and_the_session_share_one_rig(tmp_path):
    session = Session(run_dir=tmp_path, phone=Phone("news"), rig={"camera": {"width": 160, "height": 90}})
    camera = get_registry().create("camera", {"name": "mujoco"}, session)
    assert isinstance(camera.rig, MujocoRig) and rig_of(session) is camera.rig
    assert camera.capture().image.shape == (90, 160, 3)
    session.close()


def test_the_rig_needs_a_simulated_phone(tmp_path):
    with pytest.raises(PeriguruError, match="simulated"):
        get_registry().create("camera", {"name": "mujoco"}, Session(run_dir=tmp_path))


def test_plus_rig_mujoco_contour_swaps_only_the_rectifier():
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=["+rig=mujoco-contour"])
    assert (cfg.camera.name, cfg.rectifier.name, cfg.actuator.name) == ("mujoco", "contour", "mujoco")
    assert cfg.rectifier.top == "image_left" and cfg.rig.calibrator.startswith("periguru_mujoco")
