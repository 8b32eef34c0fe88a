"""The MJCF of the rig: a table, the holder plate with its markers, the phone (body, bezel, glass, screen),
the arm with its sprung stylus (arm_model), the lamp and the camera. Compiled with the textures written."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from periguru.rig.phone_case import PhoneCase

from .arm_model import arm_actuators_xml, arm_bodies_xml
from .settings import GLASS_Z, RigSettings
from .textures import PLATE_PX_PER_MM, TextureSlot, plate_image, plate_size_mm

BEZEL_SIDE_MM, BEZEL_END_MM = 3.0, 6.0  # phone body beyond the glass: left/right, top/bottom
PLATE_PRINT_BELOW = 0.0003  # the plate's print lies this far under the glass (flush holder)

# names the rest of the package looks up
GLASS_GEOM, SCREEN_FACE, SCREEN_TEXTURE, PLATE_TEXTURE, CAMERA = "glass", "screen_face", "screen", "plate", "rig_camera"


def camera_axes(position, look_at, roll_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """MuJoCo's xyaxes for a camera at `position` looking at `look_at`: image right and image up. At
    roll 0 the image's right is the world's horizontal to the viewer's right."""
    forward = np.asarray(look_at, float) - np.asarray(position, float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    if np.linalg.norm(right) < 1e-6:  # looking straight down: keep the screen's top on the image's left
        right = np.array([0.0, -1.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    a = math.radians(roll_deg)
    return right * math.cos(a) + up * math.sin(a), -right * math.sin(a) + up * math.cos(a)


def _v(values) -> str:
    return " ".join(f"{float(v):.6g}" for v in values)


def scene_xml(settings: RigSettings, case: PhoneCase, texture_size: tuple[int, int]) -> str:
    cam, light = settings.camera, settings.light
    screen_w, screen_h = case.screen_width_mm / 1000, case.screen_height_mm / 1000
    plate_w, plate_h = (v / 1000 for v in plate_size_mm(case))
    body_w, body_h = screen_w + 2 * BEZEL_SIDE_MM / 1000, screen_h + 2 * BEZEL_END_MM / 1000
    plate_px = (round(plate_w * 1000 * PLATE_PX_PER_MM), round(plate_h * 1000 * PLATE_PX_PER_MM))
    x_axis, y_axis = camera_axes(cam.position, cam.look_at, cam.roll_deg)
    lamp = np.asarray(light.lamp_position, float)
    lamp_dir = -lamp / np.linalg.norm(lamp)
    tex_w, tex_h = texture_size
    return f"""
<mujoco model="periguru_rig">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{settings.physics_timestep}" integrator="implicitfast" gravity="0 0 -9.81"/>
  <visual>
    <global offwidth="{max(cam.width, 64)}" offheight="{max(cam.height, 64)}" fovy="{cam.fovy_deg}"/>
    <headlight ambient="{_v([light.ambient] * 3)}" diffuse="0 0 0" specular="0 0 0"/>
    <quality shadowsize="2048" offsamples="{max(0, int(cam.samples))}"/>
    <map znear="0.01" zfar="20"/>
  </visual>
  <asset>
    <texture name="{PLATE_TEXTURE}" type="2d" builtin="flat" width="{plate_px[0]}" height="{plate_px[1]}" rgb1="1 1 1"/>
    <texture name="{SCREEN_TEXTURE}" type="2d" builtin="flat" width="{tex_w}" height="{tex_h}" rgb1="0 0 0"/>
    <texture name="wood" type="2d" builtin="flat" width="8" height="8" rgb1="0.55 0.42 0.30"/>
    <material name="plate" texture="{PLATE_TEXTURE}" texrepeat="1 1" specular="0.1" shininess="0.1"/>
    <material name="screen" texture="{SCREEN_TEXTURE}" texrepeat="1 1" emission="0.35" specular="0.4" shininess="0.9"
              rgba="0.9 0.9 0.9 1"/>
    <material name="table" texture="wood" texrepeat="1 1" specular="0.05"/>
    <material name="bezel" rgba="0.06 0.06 0.07 1" specular="0.5" shininess="0.6"/>
    <material name="arm" rgba="0.93 0.93 0.95 1" specular="0.3"/>
    <material name="servo" rgba="0.15 0.15 0.18 1"/>
    <material name="stylus" rgba="0.2 0.2 0.22 1"/>
  </asset>
  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="solid">
      <geom contype="1" conaffinity="1" condim="3" friction="0.6 0.005 0.0001" solref="0.004 1"/>
    </default>
  </default>
  <worldbody>
    <light name="lamp" pos="{_v(lamp)}" dir="{_v(lamp_dir)}" directional="false" castshadow="{str(bool(light.shadows)).lower()}"
           diffuse="{_v([light.lamp_strength] * 3)}" specular="0.3 0.3 0.3" cutoff="35" exponent="6"
           attenuation="1 0 0"/>
    <geom name="table" class="solid" type="box" size="0.6 0.45 0.02" pos="0 0 -0.02" material="table"/>
    <body name="holder">
      <geom name="plate_block" class="solid" type="box" size="{plate_w / 2} {plate_h / 2} {(GLASS_Z - PLATE_PRINT_BELOW) / 2}"
            pos="0 0 {(GLASS_Z - PLATE_PRINT_BELOW) / 2}" rgba="0.9 0.9 0.9 1"/>
      <geom name="plate_print" type="plane" size="{plate_w / 2} {plate_h / 2} 0.001"
            pos="0 0 {GLASS_Z - PLATE_PRINT_BELOW + 0.00002}" material="plate"/>
    </body>
    <body name="phone">
      <geom name="phone_body" class="solid" type="box" size="{body_w / 2} {body_h / 2} 0.004"
            pos="0 0 {GLASS_Z - 0.004 - 0.0001}" material="bezel"/>
      <geom name="{GLASS_GEOM}" class="solid" type="box" size="{screen_w / 2} {screen_h / 2} 0.0005"
            pos="0 0 {GLASS_Z - 0.0005}" rgba="0 0 0 0"/>
      <geom name="{SCREEN_FACE}" type="plane" size="{screen_w / 2} {screen_h / 2} 0.001"
            pos="0 0 {GLASS_Z + 0.00005}" material="screen"/>
    </body>
{arm_bodies_xml(settings.arm)}
    <camera name="{CAMERA}" mode="fixed" pos="{_v(cam.position)}" xyaxes="{_v(x_axis)} {_v(y_axis)}"
            fovy="{cam.fovy_deg}"/>
  </worldbody>
{arm_actuators_xml(settings.arm)}
</mujoco>
"""


def build_model(settings: RigSettings, case: PhoneCase, texture_size: tuple[int, int]) -> mujoco.MjModel:
    model = mujoco.MjModel.from_xml_string(scene_xml(settings, case, texture_size))
    TextureSlot(model, PLATE_TEXTURE).write(plate_image(case))
    return model
