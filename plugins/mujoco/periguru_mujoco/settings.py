"""The rig's parameters (the `rig:` section of the config): camera, light, arm, stylus, calibration.

World frame: the table top is z = 0, the screen's centre lies over the origin, the screen's right edge
points to +x and its top edge to +y. The arm stands beside the phone's right edge, facing it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from dataclasses import dataclass, field
from typing import Any

from periguru.errors import PeriguruError
from periguru.rig.kinematics import ArmGeometry, BasePose
from periguru.rig.phone_case import PhoneCase
from periguru.rig.trajectory import Motion

GLASS_Z = 0.012  # the glass (and the holder plate's printed top, flush with it) above the table, m


@dataclass
class CameraSettings:
    """A fixed camera above the phone at an angle. `position` and `look_at` in metres (world);
    `roll_deg` turns the image about the optical axis (at 0 the phone's long side runs along the image's
    width); `fovy_deg` the vertical field of view; `exposure_ev` brightens (+) or darkens (-);
    `noise` is the sensor noise's standard deviation in grey levels; `blur` a Gaussian sigma in pixels;
    `samples` the renderer's multisampling."""

    position: list[float] = field(default_factory=lambda: [-0.08, 0.0, 0.29])
    look_at: list[float] = field(default_factory=lambda: [0.0, 0.0, GLASS_Z])
    roll_deg: float = 0.0
    fovy_deg: float = 25.0
    width: int = 1920
    height: int = 1080
    exposure_ev: float = 0.0
    noise: float = 2.0
    blur: float = 0.6
    samples: int = 4  # multisample anti-aliasing: a real camera does not alias (+~0.1 s per 1920x1080 frame)


@dataclass
class LightSettings:
    """Uneven light: a spot lamp off to one side (its falloff shades the scene), a weak ambient, and
    a glare spot (the lamp's reflection on the glass: a bright blob at `glare_at`, fractions of the
    image, `glare_radius` a fraction of the image's height, `glare_strength` 0..1; 0 turns it off)."""

    lamp_position: list[float] = field(default_factory=lambda: [-0.25, 0.25, 0.55])
    lamp_strength: float = 0.5
    ambient: float = 0.25
    glare_at: list[float] = field(default_factory=lambda: [0.58, 0.42])
    glare_radius: float = 0.08
    glare_strength: float = 0.25
    shadows: bool = False  # the lamp's shadows (~0.4 s more per 1920x1080 frame on llvmpipe)


@dataclass
class ArmSettings:
    """The arm (a Yahboom DOFBOT-class 5-joint arm) and how it falls short of its model.

    `nominal_base` is where the arm is believed to stand (x, y metres, yaw degrees, world frame);
    `base_offset` how far its real base is from there (dx, dy metres, dyaw degrees) — unknown to the
    actuator, found by calibration. `repeatability_deg` bounds each servo's error per move (a normal
    distribution with that as its 3-sigma), `backlash_deg` is the dead band a servo loses when it turns
    around. The stylus tip is a sprung rubber ball: it registers only above `touch_force` newtons."""

    nominal_base: list[float] = field(default_factory=lambda: [0.12, 0.0, 180.0])
    base_offset: list[float] = field(default_factory=lambda: [0.004, -0.003, 1.5])
    shoulder_height: float = 0.10
    links: list[float] = field(default_factory=lambda: [0.082, 0.082, 0.18])
    repeatability_deg: float = 1.0
    backlash_deg: float = 0.5
    max_speed_deg_s: float = 90.0
    tip_radius: float = 0.003
    tip_stiffness: float = 150.0  # N/m of the sprung tip
    touch_force: float = 0.3  # N: lighter contact does not register on the glass
    press_depth: float = 0.006  # m the tip is driven past the surface (servo errors move it +-3 mm)
    hover_height: float = 0.02
    tap_hold: float = 0.15
    long_press_hold: float = 0.6
    press_along_axis: bool = True  # press down the leaning stylus's own axis (straight down slides its sprung tip)
    park: list[float] = field(default_factory=lambda: [90.0, -20.0, 60.0, 60.0, 0.0])  # degrees, out of view
    seed: int = 0

    def geometry(self) -> ArmGeometry:
        upper_arm, forearm, hand = self.links
        speed = math.radians(self.max_speed_deg_s)
        return ArmGeometry(
            shoulder_height=self.shoulder_height,
            upper_arm=upper_arm,
            forearm=forearm,
            hand=hand,
            max_speed=(speed,) * 4 + (speed * 4 / 3,),
        )

    def motion(self) -> Motion:
        return Motion(
            hover_height=self.hover_height,
            press_depth=self.press_depth,
            tap_hold=self.tap_hold,
            long_press_hold=self.long_press_hold,
            along_axis=self.press_along_axis,
        )

    def nominal(self) -> BasePose:
        x, y, yaw = self.nominal_base
        return BasePose(x, y, math.radians(yaw))

    def true_base(self) -> BasePose:
        dx, dy, dyaw = self.base_offset
        return self.nominal().moved(dx, dy, math.radians(dyaw))

    def park_angles(self) -> list[float]:
        return [math.radians(v) for v in self.park]


@dataclass
class CalibrationSettings:
    """Where the calibration file lives: `path` if given, else `dir`/<rig hash>.json, `dir` defaulting
    to $PERIGURU_CALIBRATION_DIR or ~/.cache/periguru/calibration. `grid` taps per side (grid x grid
    points); `max_error_mm` the residual above which a calibration is refused."""

    dir: str = ""
    path: str = ""
    grid: int = 5
    max_error_mm: float = 2.0


@dataclass
class RigSettings:
    camera: CameraSettings = field(default_factory=CameraSettings)
    light: LightSettings = field(default_factory=LightSettings)
    arm: ArmSettings = field(default_factory=ArmSettings)
    calibration: CalibrationSettings = field(default_factory=CalibrationSettings)
    physics_timestep: float = 0.002
    texture_scale: float = 1.0  # the screen texture's size relative to the phone's pixels
    seed: int = 0

    @classmethod
    def from_dict(cls, values: dict | None) -> RigSettings:
        values = dict(values or {})
        values.pop("name", None)
        values.pop("calibrator", None)
        return _build(cls, values, "rig")

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    def case(self, width_px: int = 1080, height_px: int = 2340) -> PhoneCase:
        return PhoneCase(screen_width_px=width_px, screen_height_px=height_px)

    def identity(self, width_px: int, height_px: int) -> str:
        """A hash of what a calibration depends on: the camera's pose, the arm's base (nominal and true),
        its links, the phone case and the screen's pixels. Light, noise and servo errors are left out."""
        c = self.camera
        parts = {
            "camera": [c.position, c.look_at, c.roll_deg, c.fovy_deg, c.width, c.height],
            "arm": [
                self.arm.nominal_base,
                self.arm.base_offset,
                self.arm.shoulder_height,
                self.arm.links,
                self.arm.tip_radius,
            ],
            "case": dataclasses.asdict(self.case(width_px, height_px)),
        }
        text = json.dumps(parts, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def _build(cls, values: dict, where: str) -> Any:
    known = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - set(known))
    if unknown:
        raise PeriguruError(f"{where} has no setting {', '.join(unknown)}; its settings: {', '.join(known)}")
    kwargs = {}
    for name, value in values.items():
        default = known[name].default_factory() if known[name].default_factory is not dataclasses.MISSING else None
        if dataclasses.is_dataclass(default):
            kwargs[name] = _build(type(default), dict(value or {}), f"{where}.{name}")
        else:
            kwargs[name] = list(value) if isinstance(value, (list, tuple)) else value
    return cls(**kwargs)
