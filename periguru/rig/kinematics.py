"""Kinematics of a 5-joint DOFBOT-class arm holding a stylus (numpy only: a real arm driver reuses it).

Joints, in order: base yaw (about the vertical), shoulder pitch, elbow pitch, wrist pitch, wrist roll
(about the stylus). Angles are radians; 0 everywhere is the arm standing straight up. The pitch joints
are relative to the link before: positive tilts the next link forward (away from the base, towards the
arm's +x once the base yaw is applied). The arm's own frame: origin on the table under the base yaw
axis, x forward at zero yaw, z up; metres.

The stylus tip is the centre of its rubber ball. The stylus points straight down when the pitch angles
add up to pi; `solve` keeps it vertical when it can and tilts it (the tip ahead of the wrist) only as
far as the target needs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import PeriguruError

JOINTS = ("base_yaw", "shoulder", "elbow", "wrist_pitch", "wrist_roll")


class UnreachableError(PeriguruError):
    """A target the arm cannot reach with its joint limits (or that lies outside its workspace)."""


def _deg(*values: float) -> tuple[float, ...]:
    return tuple(math.radians(v) for v in values)


@dataclass(frozen=True)
class ArmGeometry:
    """Link lengths (the paper: 8.2 / 8.2 / 18 cm, the last including the stylus), the shoulder's height
    above the table, joint limits (a DOFBOT's servos turn 0..180 degrees, about +-90 from upright;
    the elbow and the wrist here bend a little further forward) and servo speed limits."""

    shoulder_height: float = 0.10
    upper_arm: float = 0.082
    forearm: float = 0.082
    hand: float = 0.18
    lower: tuple[float, ...] = field(default=_deg(-90, -90, -90, -100, -90))
    upper: tuple[float, ...] = field(default=_deg(90, 90, 135, 120, 90))
    max_speed: tuple[float, ...] = field(default=_deg(90, 90, 90, 90, 120))  # rad/s
    max_tilt: float = math.radians(50)  # how far from vertical the stylus may lean to reach
    base_radius: float = 0.05  # the base's footprint: the stylus keeps out of it
    floor: float = 0.0  # the table's height in the arm's frame: nothing below it can be reached

    def __post_init__(self):
        for name in ("lower", "upper", "max_speed"):
            if len(getattr(self, name)) != len(JOINTS):
                raise PeriguruError(f"the arm's {name} needs {len(JOINTS)} values ({', '.join(JOINTS)})")
        if any(lo >= hi for lo, hi in zip(self.lower, self.upper)):
            raise PeriguruError("every joint's lower limit must be below its upper limit")

    @property
    def reach(self) -> float:
        """The farthest the wrist pitch axis can be from the shoulder."""
        return self.upper_arm + self.forearm

    def within_limits(self, q, tolerance: float = 1e-9) -> bool:
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= np.asarray(self.lower) - tolerance) and np.all(q <= np.asarray(self.upper) + tolerance))

    def violations(self, q) -> list[str]:
        out = []
        for name, value, lo, hi in zip(JOINTS, q, self.lower, self.upper):
            if not lo - 1e-9 <= value <= hi + 1e-9:
                out.append(
                    f"{name} {math.degrees(value):.1f} deg (limits {math.degrees(lo):.0f}..{math.degrees(hi):.0f})"
                )
        return out


@dataclass(frozen=True)
class Pose:
    """The stylus tip (x, y, z in the arm's frame) and the stylus direction, tip minus wrist, unit."""

    tip: np.ndarray
    direction: np.ndarray
    elbow: np.ndarray
    wrist: np.ndarray

    @property
    def tilt(self) -> float:
        """Angle of the stylus from straight down, radians."""
        return float(math.acos(max(-1.0, min(1.0, -self.direction[2]))))


def forward(geometry: ArmGeometry, q) -> Pose:
    """Where the stylus tip is for joint angles q (5 values)."""
    q0, q1, q2, q3 = (float(v) for v in list(q)[:4])
    a1, a2, a3 = q1, q1 + q2, q1 + q2 + q3  # link angles from vertical, in the arm's vertical plane
    r_elbow, z_elbow = geometry.upper_arm * math.sin(a1), geometry.shoulder_height + geometry.upper_arm * math.cos(a1)
    r_wrist, z_wrist = r_elbow + geometry.forearm * math.sin(a2), z_elbow + geometry.forearm * math.cos(a2)
    r_tip, z_tip = r_wrist + geometry.hand * math.sin(a3), z_wrist + geometry.hand * math.cos(a3)
    c, s = math.cos(q0), math.sin(q0)

    def world(r: float, z: float) -> np.ndarray:
        return np.array([r * c, r * s, z])

    tip, wrist = world(r_tip, z_tip), world(r_wrist, z_wrist)
    return Pose(tip=tip, direction=(tip - wrist) / geometry.hand, elbow=world(r_elbow, z_elbow), wrist=wrist)


def _planar_solutions(geometry: ArmGeometry, r: float, z: float, tilt: float) -> list[tuple[float, float, float]]:
    """(shoulder, elbow, wrist) that put the tip at (r, z) in the arm's plane with the stylus leaning
    `tilt` from vertical (positive: tip farther out than the wrist)."""
    r_wrist = r - geometry.hand * math.sin(tilt)
    z_wrist = z + geometry.hand * math.cos(tilt) - geometry.shoulder_height
    l1, l2 = geometry.upper_arm, geometry.forearm
    cos_elbow = (r_wrist**2 + z_wrist**2 - l1**2 - l2**2) / (2 * l1 * l2)
    if abs(cos_elbow) > 1.0:
        return []
    out = []
    for sign in (1.0, -1.0):
        q2 = sign * math.acos(cos_elbow)
        # the angle from vertical of the shoulder-to-wrist line, less the elbow's share
        q1 = math.atan2(r_wrist, z_wrist) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2))
        q3 = (math.pi - tilt) - q1 - q2
        out.append((q1, q2, math.atan2(math.sin(q3), math.cos(q3))))
    return out


def _tilts(max_tilt: float, step: float, prefer: float = 0.0) -> list[float]:
    """Stylus tilts to try, nearest `prefer` first."""
    count = int(math.floor(max_tilt / step + 1e-9))
    tilts = [k * step for k in range(-count, count + 1)]
    if -max_tilt - 1e-9 <= prefer <= max_tilt + 1e-9:
        tilts.append(prefer)
    return sorted(tilts, key=lambda t: (abs(t - prefer), abs(t)))


def tilt_of(q) -> float:
    """The stylus's lean from straight down in the arm's plane (positive: the tip farther out)."""
    lean = math.pi - float(q[1] + q[2] + q[3])
    return math.atan2(math.sin(lean), math.cos(lean))


def solve(
    geometry: ArmGeometry,
    target,
    current=None,
    roll: float = 0.0,
    tilt_step: float = math.radians(1.0),
    keep_tilt: bool = False,
    tilt: float | None = None,
    exact_tilt: bool = False,
) -> np.ndarray:
    """Joint angles that put the stylus tip at `target` (x, y, z in the arm's frame), the stylus as
    near vertical as the limits allow (with `keep_tilt`, as near the tilt of `current` as they allow:
    a path then moves smoothly; with `tilt`, as near that lean, and with `exact_tilt` at that lean
    only); of two elbow solutions, the one nearer `current`.
    Raises UnreachableError saying why when no angles within the limits reach it."""
    x, y, z = (float(v) for v in target)
    if not all(math.isfinite(v) for v in (x, y, z)):
        raise UnreachableError(f"the target ({x}, {y}, {z}) is not a finite point")
    r = math.hypot(x, y)
    current = np.zeros(len(JOINTS)) if current is None else np.asarray(current, dtype=float)
    yaw = math.atan2(y, x) if r > 1e-6 else float(current[0])
    lower, upper = np.asarray(geometry.lower), np.asarray(geometry.upper)
    where = f"({x * 1000:.0f}, {y * 1000:.0f}, {z * 1000:.0f}) mm"
    if not lower[0] <= yaw <= upper[0]:
        raise UnreachableError(
            f"the point {where} lies {math.degrees(yaw):.0f} deg around the base, beyond its "
            f"limits of {math.degrees(lower[0]):.0f}..{math.degrees(upper[0]):.0f} deg"
        )
    longest = geometry.reach + geometry.hand
    distance = math.hypot(r, z - geometry.shoulder_height)
    if distance > longest:
        raise UnreachableError(
            f"the point {where} is {distance * 1000:.0f} mm from the shoulder, beyond the arm's "
            f"reach of {longest * 1000:.0f} mm"
        )
    if r < geometry.base_radius and z < geometry.shoulder_height:
        raise UnreachableError(
            f"the point {where} is within {geometry.base_radius * 1000:.0f} mm of the base's "
            f"axis, inside the arm's own base"
        )
    if z < geometry.floor:
        raise UnreachableError(f"the point {where} lies below the table the arm stands on")
    roll = min(max(roll, lower[4]), upper[4])
    if tilt is not None:
        prefer = tilt
    else:
        prefer = tilt_of(current) if keep_tilt and current is not None and np.any(current) else 0.0
    leans = [prefer] if exact_tilt and tilt is not None else _tilts(geometry.max_tilt, tilt_step, prefer)
    for lean in leans:
        candidates = []
        for q1, q2, q3 in _planar_solutions(geometry, r, z, lean):
            q = np.array([yaw, q1, q2, q3, roll])
            if geometry.within_limits(q):
                candidates.append(q)
        if candidates:
            return min(candidates, key=lambda q: float(np.sum((q - current) ** 2)))
    if len(leans) == 1:
        raise UnreachableError(
            f"no joint angles within the limits put the stylus tip at {where} with the stylus leaning "
            f"{math.degrees(prefer):.0f} deg (the target is {r * 1000:.0f} mm out from the base and "
            f"{z * 1000:.0f} mm up)"
        )
    raise UnreachableError(
        f"no joint angles within the limits put the stylus tip at {where} with the stylus "
        f"within {math.degrees(geometry.max_tilt):.0f} deg of vertical (the target is "
        f"{r * 1000:.0f} mm out from the base and {z * 1000:.0f} mm up)"
    )


def reachable(geometry: ArmGeometry, target) -> bool:
    try:
        solve(geometry, target)
    except UnreachableError:
        return False
    return True


@dataclass(frozen=True)
class BasePose:
    """Where an arm's base stands in another frame (the world, or the phone's): x, y on the table
    (metres), yaw (radians) and z (the table's height under it)."""

    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    z: float = 0.0

    def to_arm(self, point) -> np.ndarray:
        """A point of the outer frame in the arm's frame."""
        p = np.asarray(point, dtype=float) - np.array([self.x, self.y, self.z])
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([c * p[0] + s * p[1], -s * p[0] + c * p[1], p[2]])

    def from_arm(self, point) -> np.ndarray:
        p = np.asarray(point, dtype=float)
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([c * p[0] - s * p[1] + self.x, s * p[0] + c * p[1] + self.y, p[2] + self.z])

    def moved(self, dx: float, dy: float, dyaw: float) -> BasePose:
        return BasePose(self.x + dx, self.y + dy, self.yaw + dyaw, self.z)

    def to_list(self) -> list[float]:
        return [self.x, self.y, self.yaw, self.z]
