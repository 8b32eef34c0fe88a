"""The calibration runner of the simulated rig: the arm taps a grid of points of its own frame on the
calibration screen, the camera (through the rig's rectifier) finds each dot, and the homography from
screen pixels to arm coordinates is fitted and saved. `ensure_calibrated(rig)` reuses a valid file or
makes one: the benchmark's one call. `periguru calibrate +rig=mujoco` runs `calibrate_from_config`."""

from __future__ import annotations

import math

import numpy as np

from periguru.errors import PeriguruError
from periguru.rig.calibration import (
    Calibration,
    CalibrationError,
    calibration_path,
    find_new_dot,
    new_calibration,
    require_calibration,
)
from periguru.rig.kinematics import UnreachableError

from .calibration_screen import CalibrationScreen
from .rig import MujocoRig
from .settings import RigSettings

HOW = "periguru calibrate +rig=mujoco"
# The arm's plane is the glass's, so screen pixels map to arm metres by an affine map; a full homography
# fits its 2 perspective terms to servo noise and errs up to 4 mm beyond the tapped grid (at the edges).
FIT = "affine"
MARGIN = (
    0.2,
    0.12,
)  # the grid keeps this share of the screen's width / height from its edges: room for a base ~1 cm off


def rig_id(rig: MujocoRig) -> str:
    return rig.settings.identity(rig.phone.width, rig.phone.height)


def file_of(rig: MujocoRig):
    c = rig.settings.calibration
    return calibration_path(rig_id(rig), c.dir or None, c.path or None)


def default_rectifier(rig: MujocoRig):
    from periguru.plugins import get_registry

    return get_registry().create("rectifier", {"name": "markers", "width": rig.phone.width, "height": rig.phone.height})


def grid_points(rig: MujocoRig, grid: int) -> list[tuple[float, float]]:
    """Arm-frame points over a grid of the screen, placed with the arm's *nominal* base (all the
    calibration knows beforehand)."""
    w, h = rig.phone.width, rig.phone.height
    us = np.linspace(MARGIN[0] * w, (1 - MARGIN[0]) * w, grid)
    vs = np.linspace(MARGIN[1] * h, (1 - MARGIN[1]) * h, grid)
    return [rig.nominal_screen_to_arm(u, v) for v in vs for u in us]


def calibrate(rig: MujocoRig, rectifier=None, grid: int | None = None, log=None) -> Calibration:
    """Tap the grid on the calibration screen, find the dots, fit the homography. The rig's phone is
    swapped for the calibration screen meanwhile and given back after."""
    grid = grid or rig.settings.calibration.grid
    if grid < 2:
        raise CalibrationError(f"rig.calibration.grid must be at least 2 (a {grid}x{grid} grid fits no homography)")
    rectifier = rectifier or default_rectifier(rig)
    phone = rig.phone
    screen = CalibrationScreen(phone.width, phone.height, rig.case.screen_width_mm)
    rig.show(screen)
    try:
        before = rectifier.rectify(rig.capture())
        seen, tapped = [], []
        for i, (x, y) in enumerate(grid_points(rig, grid)):
            try:
                touch = rig.tap(x, y)
            except UnreachableError as exc:
                raise CalibrationError(
                    f"calibration point {i + 1} is out of the arm's reach ({exc}): move the arm "
                    f"nearer the phone or fix rig.arm.nominal_base"
                ) from None
            after = rectifier.rectify(rig.capture())
            dot = find_new_dot(before, after)
            if dot is None:
                why = "the tap did not register" if not touch.registered else "the camera did not see its dot"
                raise CalibrationError(
                    f"calibration point {i + 1} at arm ({x * 1000:.0f}, {y * 1000:.0f}) mm: {why} "
                    f"(max force {touch.max_force:.2f} N); check rig.arm.touch_force and the light"
                )
            seen.append(dot)
            tapped.append((x, y))
            before = after
            if log:
                log(
                    f"  point {i + 1:>2}/{grid * grid}: arm ({x * 1000:6.1f}, {y * 1000:6.1f}) mm -> screen "
                    f"({dot[0]:6.1f}, {dot[1]:6.1f}) px"
                )
    finally:
        rig.show(phone)
    c = rig.settings.camera
    return new_calibration(
        seen,
        tapped,
        (phone.width, phone.height),
        rig_id(rig),
        camera_pose={
            "position": c.position,
            "look_at": c.look_at,
            "roll_deg": c.roll_deg,
            "fovy_deg": c.fovy_deg,
            "resolution": [c.width, c.height],
        },
        nominal_base=rig.settings.arm.nominal_base,
        model=FIT,
    )


def check_quality(calibration: Calibration, rig: MujocoRig) -> None:
    limit = rig.settings.calibration.max_error_mm
    if not math.isfinite(calibration.residual_mm) or calibration.residual_mm > limit:
        raise CalibrationError(
            f"the calibration's residual error is {calibration.residual_mm:.2f} mm, above "
            f"rig.calibration.max_error_mm = {limit}: the dots were found poorly (light, blur?) "
            f"or the arm is loose; try again or raise the limit"
        )


def load_calibration(rig: MujocoRig) -> Calibration:
    """The saved calibration for this rig, or a CalibrationError that says how to make one."""
    return require_calibration(file_of(rig), rig_id(rig), HOW)


def ensure_calibrated(rig: MujocoRig, rectifier=None, log=None) -> Calibration:
    """The saved calibration if it fits this rig, else a fresh one (made, checked and saved). Simulation
    only: a real rig is calibrated on purpose, with `periguru calibrate`."""
    try:
        calibration = load_calibration(rig)
        if _is_affine(calibration):
            return calibration  # else a file from before the affine fit: made again
    except CalibrationError:
        pass
    calibration = calibrate(rig, rectifier, log=log)
    check_quality(calibration, rig)
    calibration.save(file_of(rig))
    return calibration


def _is_affine(calibration: Calibration) -> bool:
    return bool(np.allclose(np.asarray(calibration.homography, float)[2], [0.0, 0.0, 1.0]))


def calibrate_from_config(cfg) -> Calibration:
    """`periguru calibrate +rig=mujoco [rig.…=…]`: calibrate the rig the config describes and save the file."""
    from omegaconf import OmegaConf

    from periguru.plugins import get_registry

    settings = RigSettings.from_dict(OmegaConf.to_container(cfg.rig, resolve=True))
    phone_cfg = cfg.get("phone", {})
    size = (int(phone_cfg.get("width", 1080)), int(phone_cfg.get("height", 2340)))
    rig = MujocoRig(CalibrationScreen(*size), settings, seed=int(cfg.get("seed", 0)))
    try:
        rectifier_cfg = (
            OmegaConf.to_container(cfg.rectifier, resolve=True) if cfg.get("rectifier") else {"name": "markers"}
        )
        rectifier_cfg.setdefault("width", size[0])
        rectifier_cfg.setdefault("height", size[1])
        rectifier = get_registry().create("rectifier", rectifier_cfg)
        print(
            f"Calibrating the rig {rig_id(rig)}: {settings.calibration.grid}x{settings.calibration.grid} taps",
            flush=True,
        )
        calibration = calibrate(rig, rectifier, log=lambda line: print(line, flush=True))
        check_quality(calibration, rig)
        path = calibration.save(file_of(rig))
    except PeriguruError:
        raise
    finally:
        rig.close()
    print(
        f"Calibration written to {path}: residual {calibration.residual_mm:.2f} mm RMS "
        f"(max {calibration.max_residual_mm:.2f} mm) over {len(calibration.points)} points",
        flush=True,
    )
    return calibration
