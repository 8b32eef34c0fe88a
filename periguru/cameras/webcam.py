"""Camera `webcam`: OpenCV's VideoCapture on a camera index (`0`), a device (`/dev/video2`), a
stream URL (`rtsp://...`, `http://...`) or a video file. Its frames feed the `markers` or
`contour` rectifier, which finds the phone's screen in them.

Resolution and exposure are asked of the device (it may give something else: the frame says what
it gave); the first `warmup_frames` are thrown away while auto-exposure and focus settle; before
each capture a live camera's buffered frames are dropped so that the picture is of now.
"""

from __future__ import annotations

import glob
import os
import re
import sys
import time

import numpy as np

from .. import hookimpl
from ..errors import HardwareError, PluginError
from ..screen import Frame

URL = re.compile(r"^[a-z][a-z0-9+.-]*://", re.I)


def quiet_opencv() -> None:
    """OpenCV prints its own multi-line warnings for a camera it cannot open; the message here says it."""
    import cv2

    try:
        cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)
    except AttributeError:  # an OpenCV build without the logging module
        os.environ.setdefault("OPENCV_LOG_LEVEL", "OFF")


def video_devices() -> list[str]:
    return sorted(glob.glob("/dev/video*"))


def describe(source: str) -> str:
    return f"camera index {source}" if source.isdigit() else f"stream {source}" if URL.match(source) else source


def open_problem(source: str) -> str:
    """What to check when `source` cannot be opened."""
    devices = ", ".join(video_devices()) or "none"
    if source.isdigit() or source.startswith("/dev/"):
        path = f"/dev/video{source}" if source.isdigit() else source
        if not os.path.exists(path):
            return (
                f"there is no camera at {describe(source)} ({path} does not exist; cameras here: {devices}): "
                "check the USB cable, then pick one with camera.source=INDEX or /dev/videoN"
            )
        if not os.access(path, os.R_OK | os.W_OK):
            return (
                f"{path} exists but this user may not open it: add yourself to the 'video' group "
                "(sudo usermod -aG video $USER, then log in again)"
            )
        return (
            f"{path} would not open: another program may be using the camera (close it), or it is not a "
            f"capture device (cameras here: {devices})"
        )
    if URL.match(source):
        return f"cannot open the stream {source}: check the address, the camera's power and that it is on this network"
    if not os.path.exists(source):
        return f"no video file {source}: check the path (camera.source=...)"
    return f"OpenCV cannot read the video file {source}: check that it is a video (mp4, avi, mkv) and not damaged"


class WebcamCamera:
    def __init__(
        self,
        source: str = "0",
        width: int = 0,
        height: int = 0,
        exposure: float = 0.0,
        warmup_frames: int = 5,
        drop_frames: int = 2,
        retries: int = 3,
        fourcc: str = "",
    ):
        import cv2

        if warmup_frames < 0 or drop_frames < 0 or retries < 1:
            raise PluginError("camera warmup_frames and drop_frames must be 0 or more, retries 1 or more")
        self.source = str(source).strip()
        self.is_file = not (self.source.isdigit() or self.source.startswith("/dev/") or URL.match(self.source))
        quiet_opencv()
        if (
            self.source.isdigit()
            and sys.platform.startswith("linux")
            and not os.path.exists(f"/dev/video{self.source}")
        ):
            raise HardwareError(open_problem(self.source))
        capture = cv2.VideoCapture(int(self.source) if self.source.isdigit() else self.source)
        if not capture.isOpened():
            raise HardwareError(open_problem(self.source))
        if fourcc:
            capture.set(cv2.CAP_PROP_FOURCC, cv2.VideoWriter_fourcc(*fourcc[:4].ljust(4)))
        if width > 0:
            capture.set(cv2.CAP_PROP_FRAME_WIDTH, width)
        if height > 0:
            capture.set(cv2.CAP_PROP_FRAME_HEIGHT, height)
        if exposure:
            capture.set(cv2.CAP_PROP_AUTO_EXPOSURE, 1)  # V4L2: 1 = manual, 3 = aperture priority (auto)
            capture.set(cv2.CAP_PROP_EXPOSURE, exposure)
        self.capture_device = capture
        self.drop_frames, self.retries = (0 if self.is_file else drop_frames), retries
        for _ in range(warmup_frames):
            capture.read()

    def capture(self) -> Frame:
        import cv2

        device = self.capture_device
        for _ in range(self.drop_frames):
            device.grab()
        for _ in range(self.retries):
            ok, image = device.read()
            if ok and image is not None and image.size:
                rgb = (
                    cv2.cvtColor(image, cv2.COLOR_BGR2RGB)
                    if image.ndim == 3
                    else cv2.cvtColor(image, cv2.COLOR_GRAY2RGB)
                )
                return Frame(np.ascontiguousarray(rgb), source=f"webcam:{self.source}", timestamp=time.time())
            if self.is_file:
                raise HardwareError(f"the video file {self.source} has no more frames")
            time.sleep(0.1)
        raise HardwareError(
            f"the {describe(self.source)} stopped sending frames: check its cable (or the stream), "
            "and that no other program took it"
        )

    def close(self) -> None:
        self.capture_device.release()


@hookimpl
def register_cameras(register):
    register("webcam", WebcamCamera)
