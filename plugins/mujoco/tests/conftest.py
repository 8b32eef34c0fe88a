import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")
pytest.importorskip("mujoco", reason="the rig needs MuJoCo: bash scripts/setup.sh --mujoco")
pytest.importorskip("periguru_mujoco", reason="the rig plugin is not installed: bash scripts/setup.sh --mujoco")

from periguru.sim.runtime.phone import Phone
from periguru_mujoco.rig import MujocoRig
from periguru_mujoco.settings import RigSettings


def small_settings(width: int = 640, height: int = 360, **arm) -> RigSettings:
    settings = RigSettings()
    settings.camera.width, settings.camera.height = width, height
    for key, value in arm.items():
        setattr(settings.arm, key, value)
    return settings


@pytest.fixture
def news_rig():
    rig = MujocoRig(Phone("news"), small_settings())
    yield rig
    rig.close()
