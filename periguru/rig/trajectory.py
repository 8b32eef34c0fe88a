"""Stylus motions as timed joint-space paths: hover -> descend -> press -> hold -> lift along the
stylus's own axis (so that its sprung tip does not slide when the stylus leans), swipes along a line on
the glass, and moves between poses, every segment slowed to the servos' speed limits.

A `Trajectory` is a list of keyframes (time, joint angles); between keyframes the joints move
linearly, and `at(t)` samples it. The arm's frame and angles are those of `kinematics`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .kinematics import ArmGeometry, UnreachableError, solve, tilt_of

TILT_STEP = math.radians(1.0)  # the leans a press tries, from the least up


def _leans(max_tilt: float, step: float) -> list[float]:
    count = int(math.floor(max_tilt / step + 1e-9))
    return [k * step for k in range(-count, count + 1)]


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
    long press 0.6 s), the descent speed (a slow approach so the press is gentle) and swipe speed.
    `along_axis`: a leaning stylus driven straight down pushes its sprung tip sideways along the glass
    by depth * tan(lean) (~1.5 mm at 14 deg: the phone reads a drag); down its own axis, at one lean from
    hover to full depth, the tip only compresses. Where no single lean reaches, it presses straight down."""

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
    along_axis: bool = False  # press down the stylus's own axis at one lean (else straight down)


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

    def axis_target(self, x: float, y: float, above: float, tilt: float) -> tuple[float, float, float]:
        """The point `above` the glass (negative: pressed in) on the axis of a stylus leaning `tilt` whose
        tip touches the glass over (x, y): where the kinematic tip must go for the real, sprung tip to
        rest on (x, y). A leaning stylus driven straight down would push its sprung tip sideways along
        the glass by depth * tan(tilt) (the phone reads a drag); along its own axis it only compresses."""
        r = math.hypot(x, y)
        back = above * math.tan(tilt)
        ux, uy = (x / r, y / r) if r > 1e-9 else (1.0, 0.0)
        return x - ux * back, y - uy * back, self.glass_z + self.tip_radius + above

    def press_tilt(self, x: float, y: float, start) -> float | None:
        """The stylus's lean for a press at (x, y) along its axis: the one nearest vertical at which the
        arm can follow the axis through (x, y) from hover down to full depth without changing it. None:
        press straight down (`along_axis` is off, or no single lean reaches)."""
        return self._one_lean([(x, y, self._heights())], start)

    def _heights(self) -> tuple[float, ...]:
        m = self.motion
        return m.hover_height, m.approach_gap, 0.0, -m.press_depth

    def _one_lean(self, points, start) -> float | None:
        """The lean nearest vertical (nearest the least one the first point needs) at which every
        (x, y, heights) of `points` is reachable on the stylus's axis; None if there is none (or
        `along_axis` is off)."""
        if not self.motion.along_axis:
            return None
        g = self.geometry
        x, y, _ = points[0]
        nearest = tilt_of(solve(g, self.tip_target(x, y, -self.motion.press_depth), start))
        for lean in sorted(_leans(g.max_tilt, TILT_STEP), key=lambda t: (abs(t - nearest), abs(t))):
            if all(self._reaches(px, py, above, lean) for px, py, heights in points for above in heights):
                return lean
        return None

    def _reaches(self, x: float, y: float, above: float, tilt: float) -> bool:
        try:
            solve(self.geometry, self.axis_target(x, y, above, tilt), tilt=tilt, exact_tilt=True)
        except UnreachableError:
            return False
        return True

    def _solve(self, x: float, y: float, above: float, tilt: float | None, current) -> np.ndarray:
        """IK for the tip `above` (x, y): on the axis of a stylus leaning `tilt`, or (None) straight over
        the point, the lean kept near `current`'s."""
        if tilt is None:
            return solve(self.geometry, self.tip_target(x, y, above), current, keep_tilt=True)
        return solve(self.geometry, self.axis_target(x, y, above, tilt), current, tilt=tilt, exact_tilt=True)

    def _append(
        self, trajectory: Trajectory, q, label: str, duration: float | None = None, hold_error: bool = False
    ) -> None:
        last = trajectory.keyframes[-1]
        if duration is None:
            duration = move_time(self.geometry, last.q, q)
        trajectory.keyframes.append(Keyframe(last.t + duration, np.asarray(q, dtype=float), label, hold_error))

    def _along_axis(
        self,
        trajectory: Trajectory,
        x: float,
        y: float,
        above_from: float,
        above_to: float,
        tilt: float | None,
        label: str,
        speed: float,
        fresh: bool = False,
    ) -> None:
        """A straight line of the tip along the stylus's axis through (x, y) on the glass (tilt None:
        vertically over it), IK every `path_step`: joint-space interpolation between two far poses would
        curve and meet the glass off target. `speed` is the vertical speed. The servos keep the error of the pose before unless
        `fresh` (a new pose reached through the air): a touching tip must not slide."""
        m = self.motion
        steps = max(1, math.ceil(abs(above_to - above_from) / m.path_step))
        for i in range(1, steps + 1):
            above = above_from + (above_to - above_from) * i / steps
            q = self._solve(x, y, above, tilt, trajectory.end)
            step_time = abs(above_to - above_from) / steps / speed
            self._append(
                trajectory,
                q,
                label if i == 1 else "path",
                move_time(self.geometry, trajectory.end, q, step_time),
                hold_error=i > 1 or not fresh,
            )

    def _down(self, trajectory: Trajectory, x: float, y: float, tilt: float | None) -> None:
        """From hover down the stylus's axis to the approach gap, a pause, then slowly into the glass."""
        m = self.motion
        self._along_axis(trajectory, x, y, m.hover_height, m.approach_gap, tilt, "descend", m.descent_speed, True)
        self._append(trajectory, trajectory.end, "settle", m.settle, hold_error=True)
        self._along_axis(trajectory, x, y, m.approach_gap, -m.press_depth, tilt, "press", m.press_speed)

    def _hover(self, start, x: float, y: float, tilt: float | None):
        """The pose over (x, y) on the stylus's axis, the press's deepest pose checked too: an unreachable
        press fails here, before the arm moves."""
        m = self.motion
        if tilt is None:
            hover = solve(self.geometry, self.tip_target(x, y, m.hover_height), start)
        else:
            hover = self._solve(x, y, m.hover_height, tilt, start)
        self._solve(x, y, -m.press_depth, tilt, hover)
        return hover

    def press(self, start, x: float, y: float, hold: float, final=None) -> Trajectory:
        """From joint angles `start`: over the point, down the stylus's axis until pressed, hold, back up
        the axis, then to `final`."""
        m = self.motion
        tilt = self.press_tilt(x, y, start)
        hover = self._hover(start, x, y, tilt)
        trajectory = Trajectory([Keyframe(0.0, np.asarray(start, dtype=float), "start")])
        self._append(trajectory, hover, "hover")
        self._down(trajectory, x, y, tilt)
        self._append(trajectory, trajectory.end, "hold", hold, hold_error=True)
        self._along_axis(trajectory, x, y, -m.press_depth, m.hover_height, tilt, "lift", m.descent_speed)
        if final is not None:
            self._append(trajectory, final, "park")
        return trajectory

    def swipe(self, start, p0, p1, final=None) -> Trajectory:
        """Down at p0, along the glass to p1 (IK every few millimetres, the tip pressed along the
        stylus's axis at one lean), rest, up, then to `final`."""
        m = self.motion
        (x0, y0), (x1, y1) = p0, p1
        length = math.hypot(x1 - x0, y1 - y0)
        steps = max(2, math.ceil(length / m.path_step))
        line = [(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps) for i in range(steps + 1)]
        ends = [(x0, y0, self._heights()), (x1, y1, self._heights())]
        tilt = self._one_lean(ends + [(x, y, (-m.press_depth,)) for x, y in line[1:-1]], start)
        hover = self._hover(start, x0, y0, tilt)
        path, q = [], hover
        for x, y in line:
            q = self._solve(x, y, -m.press_depth, tilt, q)
            path.append(q)
        trajectory = Trajectory([Keyframe(0.0, np.asarray(start, dtype=float), "start")])
        self._append(trajectory, hover, "hover")
        self._down(trajectory, x0, y0, tilt)
        step_time = length / steps / m.swipe_speed
        for q in path[1:]:
            self._append(trajectory, q, "path", move_time(self.geometry, trajectory.end, q, step_time), hold_error=True)
        self._append(trajectory, path[-1], "rest", m.swipe_rest, hold_error=True)
        self._along_axis(trajectory, x1, y1, -m.press_depth, m.hover_height, tilt, "lift", m.descent_speed)
        if final is not None:
            self._append(trajectory, final, "park")
        return trajectory

    def move(self, start, final, label: str = "park") -> Trajectory:
        trajectory = Trajectory([Keyframe(0.0, np.asarray(start, dtype=float), "start")])
        self._append(trajectory, final, label)
        return trajectory
