"""Camera `screenshot`: the simulated phone's own pixels (no camera, no distortion)."""

from __future__ import annotations

import time

from ... import hookimpl
from ...errors import PluginError
from ...screen import Frame


class ScreenshotCamera:
    def __init__(self, session=None):
        phone = getattr(session, "phone", None)
        if phone is None:
            raise PluginError(
                "the screenshot camera needs the simulated phone: run a task from the "
                "simulated suites (task.id=...), or pick a camera for real hardware"
            )
        self.phone = phone

    def capture(self) -> Frame:
        return Frame(self.phone.screenshot(), source="screenshot", timestamp=time.time())


@hookimpl
def register_cameras(register):
    register("screenshot", ScreenshotCamera)
