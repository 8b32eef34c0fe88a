"""A quick measure of the rig alone (the full benchmark is benchmarks/rig.py): calibration error against
the scene's truth, tap accuracy over a grid of targets through the calibration, simulated seconds per
tap, and wall time per agent step for physics + rendering (one frame captured, one tap), perception
excluded. `python -m periguru_mujoco.measure [--width 1920 --height 1080 --grid 7]` prints one JSON line."""

from __future__ import annotations

import argparse
import json
import tempfile
import time

import numpy as np

from periguru.sim.runtime.phone import Phone

from .calibrate import calibrate
from .rig import MujocoRig
from .settings import RigSettings

KEY_MM = 7.0  # a soft keyboard's key is about 7 mm wide: a tap within +-3.5 mm of its centre hits it


def measure(width: int = 1920, height: int = 1080, grid: int = 7, seed: int = 0) -> dict:
    settings = RigSettings()
    settings.camera.width, settings.camera.height = width, height
    settings.calibration.dir = tempfile.mkdtemp(prefix="periguru-calibration-")
    phone = Phone("news")
    rig = MujocoRig(phone, settings, seed=seed)
    calibration = calibrate(rig)
    us, vs = np.linspace(60, phone.width - 60, grid), np.linspace(120, phone.height - 120, grid + 4)
    calibration_mm = [
        np.linalg.norm(np.subtract(calibration.to_arm(u, v), rig.true_screen_to_arm(u, v))) * 1000
        for u in us
        for v in vs
    ]
    px_per_mm = phone.width / rig.case.screen_width_mm
    errors, hits, sim_s, step_ms, cpu_ms, registered = [], 0, [], [], [], 0
    for v in vs:
        for u in us:
            started, cpu_started, sim_started = time.perf_counter(), time.process_time(), float(rig.data.time)
            rig.capture()  # park, upload the screen if it changed, render, develop
            log = rig.tap(*calibration.to_arm(u, v))
            step_ms.append((time.perf_counter() - started) * 1000)
            cpu_ms.append((time.process_time() - cpu_started) * 1000)  # all threads (llvmpipe's too)
            sim_s.append(float(rig.data.time) - sim_started)
            if log.down_point is None:
                continue
            registered += 1
            dx, dy = log.down_point[0] - u, log.down_point[1] - v
            errors.append(float(np.hypot(dx, dy)))
            hits += abs(dx) <= KEY_MM / 2 * px_per_mm and abs(dy) <= KEY_MM / 2 * px_per_mm
    rig.close()
    taps = len(us) * len(vs)
    return {
        "camera": f"{width}x{height}",
        "taps": taps,
        "registered": registered,
        "calibration_residual_mm": round(calibration.residual_mm, 2),
        "calibration_error_mm": round(float(np.mean(calibration_mm)), 2),
        "calibration_error_mm_max": round(float(np.max(calibration_mm)), 2),
        "tap_error_px_p50": round(float(np.percentile(errors, 50)), 1),
        "tap_error_px_p95": round(float(np.percentile(errors, 95)), 1),
        "tap_error_mm_p95": round(float(np.percentile(errors, 95)) / px_per_mm, 2),
        "key_hit_rate": round(hits / taps, 3),
        "sim_s_per_tap": round(float(np.median(sim_s)), 2),
        "wall_ms_per_step_p50": round(float(np.median(step_ms)), 1),
        "cpu_ms_per_step_p50": round(float(np.median(cpu_ms)), 1),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--width", type=int, default=1920)
    parser.add_argument("--height", type=int, default=1080)
    parser.add_argument("--grid", type=int, default=7)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    print(json.dumps(measure(args.width, args.height, args.grid, args.seed)))


if __name__ == "__main__":
    main()
