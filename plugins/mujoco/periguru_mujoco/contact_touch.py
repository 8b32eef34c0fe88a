"""Touch from contact: the stylus tip on the glass becomes touch-down / move / up events in simulation
time, as a capacitive screen would report them. A contact lighter than the force threshold does not
register; once down, the touch holds until the force has stayed under half the threshold for
DEBOUNCE_S (a sliding rubber tip chatters on the glass for a step or two)."""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from periguru.sim.runtime.gestures import TouchEvent

MOVE_EVERY_S = 0.01  # a held touch reports its position this often
DEBOUNCE_S = 0.02  # a touch lifts only after the force has stayed low this long (as touch controllers do)


@dataclass
class TouchLog:
    """What one motion did on the glass."""

    events: list[TouchEvent] = field(default_factory=list)
    max_force: float = 0.0  # N, the strongest tip-on-glass contact seen
    contact: bool = False  # the tip touched the glass at all

    @property
    def registered(self) -> bool:
        return any(e.kind == "down" for e in self.events)

    @property
    def down_point(self) -> tuple[float, float] | None:
        return next(((e.x, e.y) for e in self.events if e.kind == "down"), None)


class GlassSensor:
    """Watches the tip-glass contact every physics step and sends the events to `deliver`."""

    def __init__(self, model: mujoco.MjModel, tip_geom: int, glass_geom: int, world_to_screen, threshold: float):
        self.model = model
        self.tip, self.glass = tip_geom, glass_geom
        self.world_to_screen = world_to_screen
        self.threshold = threshold
        self.down = False
        self.last_move_t = -1.0
        self.last_xy: tuple[float, float] | None = None
        self.low_since: float | None = None
        self._force = np.zeros(6)

    def contact(self, data: mujoco.MjData) -> tuple[float, np.ndarray | None]:
        """The normal force of the tip on the glass (N) and where they touch (world)."""
        total, where = 0.0, None
        for i in range(data.ncon):
            c = data.contact[i]
            if {int(c.geom1), int(c.geom2)} != {self.tip, self.glass}:
                continue
            mujoco.mj_contactForce(self.model, data, i, self._force)
            total += abs(float(self._force[0]))
            where = np.array(c.pos)
        return total, where

    def step(self, data: mujoco.MjData, log: TouchLog, deliver) -> None:
        force, where = self.contact(data)
        t = float(data.time)
        log.max_force = max(log.max_force, force)
        log.contact = log.contact or where is not None
        if not self.down:
            if where is not None and force >= self.threshold:
                x, y = self.world_to_screen(where)
                self._emit(TouchEvent("down", x, y, t), log, deliver)
                self.down, self.last_move_t, self.last_xy = True, t, (x, y)
            return
        if where is None or force < self.threshold / 2:
            if self.low_since is None:
                self.low_since = t
            if t - self.low_since >= DEBOUNCE_S - 1e-9:
                self._emit(TouchEvent("up", *self.last_xy, self.low_since), log, deliver)
                self.down, self.low_since = False, None
            return
        self.low_since = None
        if t - self.last_move_t >= MOVE_EVERY_S - 1e-9:
            x, y = self.world_to_screen(where)
            self._emit(TouchEvent("move", x, y, t), log, deliver)
            self.last_move_t, self.last_xy = t, (x, y)

    def release(self, data: mujoco.MjData, log: TouchLog, deliver) -> None:
        """Lift any touch still down (the motion ended pressed)."""
        if self.down and self.last_xy is not None:
            t = self.low_since if self.low_since is not None else float(data.time)
            self._emit(TouchEvent("up", *self.last_xy, t), log, deliver)
            self.down, self.low_since = False, None

    @staticmethod
    def _emit(event: TouchEvent, log: TouchLog, deliver) -> None:
        log.events.append(event)
        deliver(event)
