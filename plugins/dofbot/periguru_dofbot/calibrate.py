"""`periguru calibrate +rig=dofbot`: the arm taps a grid of points of its own frame on the phone,
which shows a page that draws a dot where it is touched (calibration_page.html: open it on the
phone); the camera finds each new dot on the rectified screen; a homography from screen pixels to
arm metres is fitted (periguru.rig.calibration) and saved where the `dofbot` actuator looks for it.

Before it, set `rig.phone_area` (x0, x1, y0, y1 in metres of the arm's frame: where the phone's screen
lies, measured with a ruler from the arm's base axis, x straight ahead of the base, y to its left).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from periguru.errors import PeriguruError
from periguru.rig.calibration import CalibrationError, calibration_path, find_new_dot, new_calibration
from periguru.rig.trajectory import Motion, Planner

from . import bus as servo_bus
from .arm import DofbotArm, Safety, ServoMap, servo_geometry
from .settings import DofbotSettings


def grid_points(area, grid: int, inset: float = 0.15) -> list[tuple[float, float]]:
    x0, x1, y0, y1 = area
    xs = np.linspace(x0 + inset * (x1 - x0), x1 - inset * (x1 - x0), grid)
    ys = np.linspace(y0 + inset * (y1 - y0), y1 - inset * (y1 - y0), grid)
    return [(float(x), float(y)) for x in xs for y in ys]


def calibrate(arm: DofbotArm, planner: Planner, camera, rectifier, area, grid: int = 4, arm_id: str = "dofbot"):
    """Tap the grid, find each dot, fit: the Calibration (not saved)."""
    screens, arms = [], []
    arm.home()
    before = rectifier.rectify(camera.capture())
    for x, y in grid_points(area, grid):
        arm.run(planner.press(arm.q, x, y, planner.motion.tap_hold, final=arm.park))
        after = rectifier.rectify(camera.capture())
        dot = find_new_dot(before, after)
        if dot is not None:
            screens.append(dot)
            arms.append((x, y))
        before = after
    if len(screens) < max(4, grid * grid // 2):
        raise CalibrationError(
            f"the camera saw {len(screens)} of {grid * grid} calibration taps: is the calibration "
            "page open on the phone, the stylus touching (rig.press_depth), the phone within "
            "rig.phone_area?"
        )
    height, width = before.shape[:2]
    return new_calibration(screens, arms, (width, height), arm_id, nominal_base=[0.0, 0.0, 0.0])


def calibrate_from_config(cfg: Any) -> None:
    from omegaconf import OmegaConf

    from periguru.plugins import get_registry

    s = DofbotSettings.from_dict(OmegaConf.to_container(cfg.rig, resolve=True))
    area, grid = tuple(s.phone_area), s.grid
    registry = get_registry()
    camera = registry.create("camera", cfg.camera)
    rectifier = registry.create("rectifier", cfg.rectifier)
    servos = ServoMap(tuple(s.servo_signs), tuple(s.servo_offsets_deg), s.gripper_deg)
    geometry = servo_geometry(servos)
    planner = Planner(geometry, s.glass_z, s.tip_radius, Motion(hover_height=s.hover_height, press_depth=s.press_depth))
    margin = 0.01
    safety = Safety(
        s.glass_z,
        s.tip_radius,
        s.max_press_depth,
        tuple(s.workspace),
        (area[0] - margin, area[1] + margin, area[2] - margin, area[3] + margin),
        s.max_servo_speed_dps,
        s.stop_file,
    )
    arm = DofbotArm(servo_bus.open_bus(s.i2c_device, s.address), geometry, servos, safety, np.radians(s.park_deg))
    calibration = calibrate(arm, planner, camera, rectifier, area, grid, s.arm_id)
    path = calibration.save(calibration_path(s.arm_id, s.calibration_dir or None, s.calibration_path or None))
    if calibration.max_residual_mm > 3.0:
        raise PeriguruError(
            f"calibration saved to {path}, but a point is off by {calibration.max_residual_mm:.1f} mm: "
            "check that the case and the arm are fixed to the table, then calibrate again"
        )
    print(f"Calibration saved to {path}: {len(calibration.points)} points, {calibration.residual_mm:.2f} mm rms")
