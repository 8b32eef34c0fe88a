"""The `rig:` section of `+rig=dofbot`: the arm's bus, how it stands to the phone, its limits."""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

from periguru.errors import PluginError


@dataclass
class DofbotSettings:
    i2c_device: str = "/dev/i2c-1"  # the expansion board's bus (Raspberry Pi: 1; Jetson Nano: 1 or 8)
    address: int = 0x15
    glass_z: float = 0.012  # m: the phone's glass above the table the arm stands on
    tip_radius: float = 0.004  # m: the stylus's rubber ball
    press_depth: float = 0.003  # m the tip goes past the glass (a capacitive stylus needs a light touch)
    max_press_depth: float = 0.008  # m: the hard limit no command passes
    hover_height: float = 0.02  # m over the glass between touches
    max_servo_speed_dps: float = 150.0  # deg/s: the fastest any servo is told to turn
    servo_signs: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0, 1.0, 1.0])
    servo_offsets_deg: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 0.0, 0.0])
    gripper_deg: float = 150.0  # servo 6, closed on the stylus
    park_deg: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 0.0, 0.0])  # upright: out of the camera's way
    workspace: list[float] = field(
        default_factory=lambda: [-0.05, 0.32, -0.16, 0.16, 0.46]
    )  # x0 x1 y0 y1 z1 (m) of the tip; upright park included
    stop_file: str = "/tmp/periguru-stop"  # touch this file to stop the arm at once (it lifts the stylus)
    back_point: list[float] = field(default_factory=lambda: [0.25, 0.975])  # Back: the nav bar's button (fractions)
    tap_hold_s: float = 0.15
    long_press_s: float = 0.8
    scroll_fraction: float = 0.5
    calibration_dir: str = ""  # default $PERIGURU_CALIBRATION_DIR, else ~/.cache/periguru/calibration
    calibration_path: str = ""
    arm_id: str = "dofbot"  # the calibration file's name: one per arm and camera set-up
    phone_area: list[float] = field(
        default_factory=lambda: [0.11, 0.264, -0.0355, 0.0355]
    )  # x0 x1 y0 y1 (m), for calibrating
    grid: int = 4  # calibration taps a grid x grid of points

    @classmethod
    def from_dict(cls, values: dict[str, Any] | None) -> DofbotSettings:
        values = {k: v for k, v in (values or {}).items() if k not in ("name", "calibrator")}
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise PluginError(
                f"rig has no setting {', '.join(unknown)} for the DOFBOT; its settings: {', '.join(sorted(known))}"
            )
        settings = cls(**values)
        if not 0 < settings.press_depth <= settings.max_press_depth <= 0.02:
            raise PluginError(
                f"rig.press_depth ({settings.press_depth} m) must be above 0 and at most rig.max_press_depth "
                f"({settings.max_press_depth} m, itself at most 0.02)"
            )
        return settings
