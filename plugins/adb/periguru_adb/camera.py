"""Camera `adb`: the phone's own screenshot (`adb exec-out screencap -p`), as RGB pixels."""

from __future__ import annotations

import io
import time

import numpy as np
from PIL import Image

from periguru.screen import Frame

from .device import DeviceLostError, shared_device


class AdbCamera:
    def __init__(self, session=None, serial: str = "", adb: str = "", timeout_s: float = 0.0):
        self.device = shared_device(session, adb, serial, timeout_s)

    def capture(self) -> Frame:
        data = self.device.screencap_png()
        try:
            image = np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))
        except OSError as error:
            raise DeviceLostError(
                f"the phone {self.device.serial} sent a broken screenshot ({error}): unlock it and check `adb devices`"
            ) from None
        return Frame(image, source=f"adb:{self.device.serial}", timestamp=time.time())
