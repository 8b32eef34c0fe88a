"""Touch events, the thresholds that tell a tap from a long press, a drag or a fling, and helpers that
make the event sequences of each gesture (used by the actuators and the reference replay)."""

from __future__ import annotations

import math
from dataclasses import dataclass

TAP_SLOP_DP = 8.0  # a press that stays within this is a tap or a long press
LONG_PRESS_S = 0.5  # a press held this long is a long press
FLING_DP_S = 1000.0  # released faster than this, a drag flings on
FLING_DECEL_DP_S2 = 6000.0
EDGE_DP = 12.0  # a drag starting this close to a side edge ...
BACK_DRAG_DP = 80.0  # ... moving inward this far is the back gesture
PAGE_DRAG_DP = 48.0  # a carousel turns its page after this much horizontal drag
VELOCITY_WINDOW_S = 0.1
KINDS = ("down", "move", "up")


@dataclass(frozen=True)
class TouchEvent:
    kind: str  # down | move | up
    x: float
    y: float
    t: float  # seconds

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"a touch event is down, move or up, not {self.kind!r}")


def tap_events(x: float, y: float, t0: float = 0.0, hold: float = 0.08) -> list[TouchEvent]:
    return [TouchEvent("down", x, y, t0), TouchEvent("up", x, y, t0 + hold)]


def long_press_events(x: float, y: float, t0: float = 0.0, hold: float = 0.8) -> list[TouchEvent]:
    return [TouchEvent("down", x, y, t0), TouchEvent("move", x, y, t0 + hold / 2), TouchEvent("up", x, y, t0 + hold)]


def swipe_events(
    x0: float,
    y0: float,
    x1: float,
    y1: float,
    duration: float = 0.3,
    t0: float = 0.0,
    steps: int = 12,
    settle: bool = True,
) -> list[TouchEvent]:
    """A drag from (x0, y0) to (x1, y1). With `settle`, the finger slows down and rests before it
    lifts, so the content moves exactly by the distance dragged; without, it is released moving
    (a fling when fast enough)."""
    events = [TouchEvent("down", x0, y0, t0)]
    for i in range(1, steps + 1):
        f = i / steps
        if settle:
            f = 1 - (1 - f) ** 2  # ease out: the velocity falls to zero at the end
        events.append(TouchEvent("move", x0 + (x1 - x0) * f, y0 + (y1 - y0) * f, t0 + duration * i / steps))
    end = t0 + duration + (0.15 if settle else 0.0)
    if settle:
        events.append(TouchEvent("move", x1, y1, end))
    events.append(TouchEvent("up", x1, y1, end + 0.01))
    return events


@dataclass
class Gesture:
    kind: str  # tap | long_press | drag | fling | back
    x0: float
    y0: float
    x1: float
    y1: float
    duration: float
    vx: float = 0.0  # release velocity, px/s
    vy: float = 0.0


def release_velocity(points: list[tuple[float, float, float]]) -> tuple[float, float]:
    """Velocity (px/s) over the last VELOCITY_WINDOW_S seconds of (x, y, t) points."""
    if len(points) < 2:
        return 0.0, 0.0
    x1, y1, t1 = points[-1]
    first = points[-2]
    for p in reversed(points[:-1]):
        first = p
        if t1 - p[2] >= VELOCITY_WINDOW_S:
            break
    dt = t1 - first[2]
    if dt <= 1e-6:
        return 0.0, 0.0
    return (x1 - first[0]) / dt, (y1 - first[1]) / dt


def classify(points: list[tuple[float, float, float]], dp: float, width: float) -> Gesture:
    """What a finished down..up sequence of (x, y, t) points was."""
    x0, y0, t0 = points[0]
    x1, y1, t1 = points[-1]
    slop = TAP_SLOP_DP * dp
    moved = max(math.hypot(x - x0, y - y0) for x, y, _ in points)
    duration = t1 - t0
    if moved <= slop:
        return Gesture("long_press" if duration >= LONG_PRESS_S else "tap", x0, y0, x1, y1, duration)
    vx, vy = release_velocity(points)
    dx = x1 - x0
    edge = EDGE_DP * dp
    from_left, from_right = x0 <= edge and dx > 0, x0 >= width - edge and dx < 0
    if (from_left or from_right) and abs(dx) >= BACK_DRAG_DP * dp and abs(dx) > abs(y1 - y0):
        return Gesture("back", x0, y0, x1, y1, duration, vx, vy)
    fast = math.hypot(vx, vy) >= FLING_DP_S * dp
    return Gesture("fling" if fast else "drag", x0, y0, x1, y1, duration, vx, vy)


def fling_distance(velocity: float, dp: float) -> float:
    """How much further a fling carries the content (px, signed like the velocity)."""
    decel = FLING_DECEL_DP_S2 * dp
    return math.copysign(velocity * velocity / (2 * decel), velocity)
