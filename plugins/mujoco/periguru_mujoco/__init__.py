"""PeriGuru plugin: the simulated rig. A MuJoCo scene of the phone on a holder plate with ArUco markers,
a fixed camera (`camera: mujoco`) and a DOFBOT-class arm with a capacitive stylus (`actuator: mujoco`),
both driving one `MujocoRig` per session. `+rig=mujoco` picks camera, rectifier and actuator together."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # offscreen rendering; set MUJOCO_GL=osmesa where EGL is missing

from periguru import hookimpl


@hookimpl
def register_cameras(register):
    from .camera import MujocoCamera

    register("mujoco", MujocoCamera)


@hookimpl
def register_actuators(register):
    from .actuator import MujocoActuator

    register("mujoco", MujocoActuator)


@hookimpl
def config_search_paths():
    return ["pkg://periguru_mujoco.conf"]
