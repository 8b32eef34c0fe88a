"""Camera `mujoco`: the rig's fixed camera looking at the phone on the table (the arm parked out of view)."""

from __future__ import annotations

from periguru.screen import Frame

from .rig import rig_of


class MujocoCamera:
    """The rig's parameters come from the config's `rig:` section (`+rig=mujoco`), shared with the
    actuator through the session."""

    def __init__(self, session=None):
        self.rig = rig_of(session)

    def capture(self) -> Frame:
        return self.rig.capture()
