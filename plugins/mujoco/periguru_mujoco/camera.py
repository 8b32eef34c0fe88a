"""Camera `mujoco`: the rig's fixed camera looking at the phone on the table (the arm parked out of view)."""

from __future__ import annotations

import time

from periguru.errors import PluginError
from periguru.screen import Frame

from .rig import MujocoRig, rig_of

BURST = 4  # frames averaged per capture: the sensor's noise halves, the screen's ~15-level steps stay


def burst_capture(rig: MujocoRig, frames: int = BURST) -> Frame:
    """A frame averaged over a burst of `frames` exposures of the still screen (the arm parked)."""
    if frames == 1:
        return rig.capture()
    started = time.perf_counter()
    rig.park()
    parked = time.perf_counter()
    image = rig.optics.develop_burst(rig.render(), frames)
    done = time.perf_counter()
    rig.timings = {"park_ms": (parked - started) * 1000, "render_ms": (done - parked) * 1000}
    return Frame(image, source="mujoco", timestamp=float(rig.data.time))


class MujocoCamera:
    """The rig's parameters come from the config's `rig:` section (`+rig=mujoco`), shared with the
    actuator through the session. `burst`: exposures averaged into each frame (the screen holds still
    while the arm is parked, as a real camera's burst mode or frame averaging would use it; 1: a single
    exposure, with all of the sensor's noise)."""

    def __init__(self, session=None, burst: int = BURST):
        if not isinstance(burst, int) or isinstance(burst, bool) or not 1 <= burst <= 64:
            raise PluginError(f"camera 'mujoco': burst is a whole number of frames from 1 to 64, not {burst!r}")
        self.burst = burst
        self.rig = rig_of(session)

    def capture(self) -> Frame:
        return burst_capture(self.rig, self.burst)
