"""Stylus motions as timed joint-space paths: hover -> descend -> press -> hold -> lift, swipes along
a line on the glass, and moves between poses, every segment slowed to the servos' speed limits.

A `Trajectory` is a list of keyframes (time, joint angles); between keyframes the joints move
linearly, and `at(t)` samples it. The arm's frame and angles are those of `kinematics`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .kinematics import ArmGeometry, solve


@dataclass(frozen=True)
class Keyframe:
    t: float
    q: np.ndarray
    label: str = ""  # hover | press | hold | lift | park | path: what the arm is doing from here on
    hold_error: bool = False  # the servos keep the error they had at the keyframe before (no new random error)


@dataclass
class Trajectory:
    keyframes: list[Keyframe] = field(default_factory=list)

    @property
    def duration(self) -> float:
        return self.keyframes[-1].t if self.keyframes else 0.0

    @property
    def end(self) -> np.ndarray:
        return self.keyframes[-1].q

    def at(self, t: float) -> np.ndarray:
        frames = self.keyframes
        if t <= frames[0].t:
            return frames[0].q
        for a, b in zip(frames, frames[1:]):
            if t <= b.t:
                f = 0.0 if b.t <= a.t else (t - a.t) / (b.t - a.t)
                return a.q + (b.q - a.q) * f
        return frames[-1].q


@dataclass(frozen=True)
class Motion:
    """How the stylus moves: heights above the glass (the paper: hover 14.5 cm and touch 12.5 cm above
    the arm's base, i.e. 2 cm of descent), how deep it presses past the surface, hold times (tap 0.15 s,
    long press 0.6 s), the descent speed (a slow approach so the press is gentle) and swipe speed."""

    hover_height: float = 0.02
    press_depth: float = 0.006
    tap_hold: float = 0.15
    long_press_hold: float = 0.6
    descent_speed: float = 0.08  # m/s from hover down to the approach gap, and for lifting
    approach_gap: float = 0.002  # m over the glass where the tip pauses before it presses
    settle: float = 0.05  # s of that pause: the servos catch up with their commands
    press_speed: float = 0.04  # m/s from the approach gap into the glass
    swipe_speed: float = 0.12  # m/s along the glass
    swipe_rest: float = 0.2  # s: rest at the end of a swipe so it lifts without flinging
    path_step: float = 0.003  # m between IK waypoints of a straight line of the tip


def move_time(geometry: ArmGeometry, q_from, q_to, minimum: float = 0.0) -> float:
    """The time a joint-space move takes with every servo at most at its speed limit."""
    delta = np.abs(np.asarray(q_to, dtype=float) - np.asarray(q_from, dtype=float))
    return float(max(minimum, np.max(delta / np.asarray(geometry.max_speed))))


class Planner:
    """Builds trajectories from stylus-tip targets (in the arm's frame, z of the glass surface known).
    Every IK failure raises kinematics.UnreachableError before the arm moves."""

    def __init__(self, geometry: ArmGeometry, glass_z: float, tip_radius: float, motion: Motion | None = None):
        self.geometry = geometry
        self.glass_z = glass_z
        self.tip_radius = tip_radius
        self.motion = motion or Motion()

    def tip_target(self, x: float, y: float, above: float) -> tuple[float, float, float]:
        """The tip ball's centre over (x, y) with its lowest point `above` the glass (negative: pressed in)."""
        return x, y, self.glass_z + self.tip_radius + above

    def _append(
        self, trajectory: Trajectory, q, label: str, duration: float | None = None, hold_error: bool = False
    ) -> None:
        last = trajectory.keyframes[-1]
        if duration is None:
            duration = move_time(self.geometry, last.q, q)
        trajectory.keyframes.append(Keyframe(last.t + duration, np.asarray(q, dtype=float), label, hold_error))

    def _vertical(
        self,
        trajectory: Trajectory,
        x: float,
        y: float,
        above_from: float,
        above_to: float,
        label: str,
        speed: float,
        fresh: bool = False,
    ) -> None:
        """A straight vertical line of the tip (IK every `path_step`): joint-space interpolation between
        two far poses would curve and meet the glass off target. The servos keep the error of the pose
        before unless `fresh` (a new pose reached through the air): a touching tip must not slide."""
        m = self.motion
        steps = max(1, math.ceil(abs(above_to - above_from) / m.path_step))
        for i in range(1, steps + 1):
            above = above_from + (above_to - above_from) * i / steps
            q = solve(self.geometry, self.tip_target(x, y, above), trajectory.end, keep_tilt=True)
            step_time = abs(above_to - above_from) / steps / speed
            self._append(
                trajectory,
                q,
                label if i == 1 else "path",
                move_time(self.geometry, trajectory.end, q, step_time),
                hold_error=i > 1 or not fresh,
            )

    def _down(self, trajectory: Trajectory, x: float, y: float) -> None:
        """From hover straight down to the approach gap, a pause, then slowly into the glass."""
        m = self.motion
        self._vertical(trajectory, x, y, m.hover_height, m.approach_gap, "descend", m.descent_speed, fresh=True)
        self._append(trajectory, trajectory.end, "settle", m.settle, hold_error=True)
        self._vertical(trajectory, x, y, m.approach_gap, -m.press_depth, "press", m.press_speed)

    def press(self, start, x: float, y: float, hold: float, final=None) -> Trajectory:
        """From joint angles `start`: over the point, straight down until pressed, hold, straight up,
        then to `final`."""
        m = self.motion
        hover = solve(self.geometry, self.tip_target(x, y, m.hover_height), start)
        solve(self.geometry, self.tip_target(x, y, -m.press_depth), hover, keep_tilt=True)  # fail before moving
        trajectory = Trajectory([Keyframe(0.0, np.asarray(start, dtype=float), "start")])
        self._append(trajectory, hover, "hover")
        self._down(trajectory, x, y)
        self._append(trajectory, trajectory.end, "hold", hold, hold_error=True)
        self._vertical(trajectory, x, y, -m.press_depth, m.hover_height, "lift", m.descent_speed)
        if final is not None:
            self._append(trajectory, final, "park")
        return trajectory

    def swipe(self, start, p0, p1, final=None) -> Trajectory:
        """Down at p0, along the glass to p1 (IK every few millimetres), rest, up, then to `final`."""
        m = self.motion
        (x0, y0), (x1, y1) = p0, p1
        length = math.hypot(x1 - x0, y1 - y0)
        steps = max(2, math.ceil(length / m.path_step))
        hover = solve(self.geometry, self.tip_target(x0, y0, m.hover_height), start)
        q = solve(self.geometry, self.tip_target(x0, y0, -m.press_depth), hover, keep_tilt=True)
        path = [q]
        for i in range(1, steps + 1):
            f = i / steps
            q = solve(
                self.geometry,
                self.tip_target(x0 + (x1 - x0) * f, y0 + (y1 - y0) * f, -m.press_depth),
                q,
                keep_tilt=True,
            )
            path.append(q)
        trajectory = Trajectory([Keyframe(0.0, np.asarray(start, dtype=float), "start")])
        self._append(trajectory, hover, "hover")
        self._down(trajectory, x0, y0)
        step_time = length / steps / m.swipe_speed
        for q in path[1:]:
            self._append(trajectory, q, "path", move_time(self.geometry, trajectory.end, q, step_time), hold_error=True)
        self._append(trajectory, path[-1], "rest", m.swipe_rest, hold_error=True)
        self._vertical(trajectory, x1, y1, -m.press_depth, m.hover_height, "lift", m.descent_speed)
        if final is not None:
            self._append(trajectory, final, "park")
        return trajectory

    def move(self, start, final, label: str = "park") -> Trajectory:
        trajectory = Trajectory([Keyframe(0.0, np.asarray(start, dtype=float), "start")])
        self._append(trajectory, final, label)
        return trajectory
