"""The arm itself: joint angles (periguru.rig.kinematics) to servo commands on the bus, every
trajectory checked before it starts (joint limits, servo speeds, press depth, workspace), and an
emergency stop (Ctrl-C, or a stop file appearing) that halts the motion and lifts the stylus."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

from periguru.errors import HardwareError
from periguru.rig.kinematics import ArmGeometry, UnreachableError, forward, solve
from periguru.rig.trajectory import Trajectory, move_time

from .bus import ServoBus
from .protocol import servo_range, torque, write_six

WAIT_SLICE_S = 0.02  # how often a running move looks for the stop file


class EmergencyStop(KeyboardInterrupt):
    """The stop file appeared (or Ctrl-C came) while the arm moved: it lifted the stylus and stopped.
    A KeyboardInterrupt, so that the run ends here (the episode is saved as interrupted)."""


class UnsafeMotion(HardwareError):
    """A motion the arm refuses before it starts (the message says which limit)."""


@dataclass
class Safety:
    glass_z: float  # the glass surface's height in the arm's frame (m)
    tip_radius: float  # the stylus ball's radius (m)
    max_press_depth: float = 0.008  # m: no command puts the tip deeper past the glass than this
    workspace: tuple[float, float, float, float, float] = (-0.05, 0.32, -0.16, 0.16, 0.46)  # x0, x1, y0, y1, z1
    touch_area: tuple[float, float, float, float] | None = None  # x0, x1, y0, y1 where the tip may be near the glass
    max_servo_speed_dps: float = 150.0  # deg/s: no servo is ever told to move faster
    stop_file: str = ""


@dataclass
class ServoMap:
    """Arm_Lib angles from kinematic joint angles: 90 + sign * degrees + offset for servos 1-5; the
    gripper (servo 6) stays closed on the stylus."""

    signs: tuple[float, ...] = (1, 1, 1, 1, 1)
    offsets_deg: tuple[float, ...] = (0, 0, 0, 0, 0)
    gripper_deg: float = 150.0

    def angles(self, q) -> list[float]:
        joints = [90.0 + s * math.degrees(float(v)) + o for v, s, o in zip(q, self.signs, self.offsets_deg)]
        return joints + [self.gripper_deg]


def servo_geometry(servos: ServoMap, margin_deg: float = 2.0) -> ArmGeometry:
    """The kinematic arm with the joint limits the servos really have (0..180 degrees about 90 =
    upright, after the map's signs and offsets), a little inside them."""
    lower, upper = [], []
    for servo, (sign, offset) in enumerate(zip(servos.signs, servos.offsets_deg), start=1):
        lo, hi = servo_range(servo)
        ends = sorted(((lo - 90 - offset) / sign, (hi - 90 - offset) / sign))
        lower.append(math.radians(max(ends[0], -90) + margin_deg))
        upper.append(math.radians(min(ends[1], 90) - margin_deg))
    return ArmGeometry(lower=tuple(lower), upper=tuple(upper))


class DofbotArm:
    def __init__(
        self,
        bus: ServoBus,
        geometry: ArmGeometry,
        servos: ServoMap,
        safety: Safety,
        park: np.ndarray,
        park_time_s: float = 2.0,
    ):
        self.bus, self.geometry, self.servos, self.safety = bus, geometry, servos, safety
        self.park = np.asarray(park, dtype=float)
        self.q: np.ndarray | None = None  # the last commanded joint angles (None: not known yet)
        self.park_time_s = park_time_s

    # ------------------------------------------------------------------ checks
    def stop_requested(self) -> bool:
        return bool(self.safety.stop_file) and os.path.exists(self.safety.stop_file)

    def check(self, trajectory: Trajectory) -> None:
        """Refuse the whole trajectory, before anything moves, if any keyframe breaks a limit."""
        s = self.safety
        deepest = s.glass_z + s.tip_radius - s.max_press_depth
        x0, x1, y0, y1, z1 = s.workspace
        for frame in trajectory.keyframes:
            problems = self.geometry.violations(frame.q)
            if problems:
                raise UnsafeMotion(f"the arm refuses a move past its joint limits: {'; '.join(problems)}")
            for servo, angle in enumerate(self.servos.angles(frame.q), start=1):
                lo, hi = servo_range(servo)
                if not lo <= angle <= hi:
                    raise UnsafeMotion(
                        f"servo {servo} would turn to {angle:.1f} deg, outside {lo:.0f}..{hi:.0f}: "
                        "check the servo offsets of the calibration"
                    )
            tip = forward(self.geometry, frame.q).tip
            if tip[2] < deepest - 1e-4:
                raise UnsafeMotion(
                    f"the stylus would press {(s.glass_z + s.tip_radius - tip[2]) * 1000:.1f} mm into "
                    f"the glass; the limit is {s.max_press_depth * 1000:.1f} mm"
                )
            if not (x0 <= tip[0] <= x1 and y0 <= tip[1] <= y1 and tip[2] <= z1):
                raise UnsafeMotion(
                    f"the stylus would leave the workspace at ({tip[0] * 1000:.0f}, {tip[1] * 1000:.0f}, "
                    f"{tip[2] * 1000:.0f}) mm"
                )
            near_glass = tip[2] < s.glass_z + s.tip_radius + 0.005
            if near_glass and s.touch_area is not None:
                tx0, tx1, ty0, ty1 = s.touch_area
                if not (tx0 <= tip[0] <= tx1 and ty0 <= tip[1] <= ty1):
                    raise UnsafeMotion(
                        f"the stylus would come down at ({tip[0] * 1000:.0f}, {tip[1] * 1000:.0f}) mm, "
                        "off the phone's screen"
                    )

    # ------------------------------------------------------------------ moving
    def command(self, q, seconds: float) -> None:
        """One move of all servos to `q` over `seconds`, never faster than the speed limit."""
        angles = self.servos.angles(q)
        if self.q is not None:
            fastest = max(abs(a - b) for a, b in zip(angles[:5], self.servos.angles(self.q)[:5]))
            seconds = max(seconds, fastest / self.safety.max_servo_speed_dps)
        for register, data in write_six(angles, seconds * 1000):
            self.bus.write(register, data)
        self.q = np.asarray(q, dtype=float)
        self.wait(seconds)

    def wait(self, seconds: float) -> None:
        end = self.bus.now() + seconds
        while True:
            if self.stop_requested():
                raise EmergencyStop(f"the stop file {self.safety.stop_file} appeared")
            left = end - self.bus.now()
            if left <= 0:
                return
            self.bus.wait(min(WAIT_SLICE_S, left))

    def home(self) -> None:
        """To the park pose, slowly: where the arm was is not known."""
        if self.stop_requested():
            raise HardwareError(f"the stop file {self.safety.stop_file} is there: remove it to let the arm move")
        self.bus.write(*torque(True))
        self.q = None
        self.command(self.park, self.park_time_s)

    def run(self, trajectory: Trajectory) -> None:
        """Check the whole trajectory, then move through it; on an emergency stop lift and stop."""
        if self.stop_requested():
            raise EmergencyStop(f"the stop file {self.safety.stop_file} is there: remove it to move the arm")
        self.check(trajectory)
        try:
            for before, frame in zip(trajectory.keyframes, trajectory.keyframes[1:]):
                self.command(frame.q, frame.t - before.t)
        except KeyboardInterrupt:
            self.lift()
            raise

    def lift(self) -> None:
        """Straight up from where the stylus was last sent (3 cm), at once and within the speed limit;
        to the park pose if that cannot be solved."""
        if self.q is None:
            return
        tip = forward(self.geometry, self.q).tip
        try:
            up = solve(self.geometry, (tip[0], tip[1], max(tip[2], self.safety.glass_z) + 0.03), self.q, keep_tilt=True)
        except UnreachableError:
            up = self.park
        seconds = max(0.2, move_time(self.geometry, self.q, up))
        angles = self.servos.angles(up)
        for register, data in write_six(angles, seconds * 1000):
            self.bus.write(register, data)
        self.q = np.asarray(up, dtype=float)
