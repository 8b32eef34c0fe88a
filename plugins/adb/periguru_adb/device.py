"""One Android phone over adb: which one, how big, and every command run as a subprocess.

Errors are `periguru.errors.PeriguruError`s written as one line that says what to check: adb not
installed, no phone, a phone that has not allowed this computer, an offline phone, several phones
and no serial, and a phone lost in the middle of an episode.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from dataclasses import dataclass

from periguru.errors import HardwareError

SERIAL_VARIABLE = "ANDROID_SERIAL"  # adb's own variable for the device to use
CHECK = "check `adb devices`"


class AdbError(HardwareError):
    """adb is missing or the phone cannot be used; the message says what to check."""


class DeviceLostError(AdbError):
    """The phone answered before and stopped answering during the episode (cable, sleep, revoked)."""


def find_adb(adb: str = "adb") -> str:
    path = shutil.which(adb) or (adb if os.path.isfile(adb) and os.access(adb, os.X_OK) else None)
    if path is None:
        raise AdbError(
            f"adb is not installed or not on PATH (looked for {adb!r}): install Android's "
            "platform-tools (Debian/Ubuntu: apt install adb), or name it with rig.adb=/path/to/adb"
        )
    return path


def parse_devices(listing: str) -> dict[str, str]:
    """`adb devices` output -> {serial: state} (device, unauthorized, offline, ...)."""
    devices = {}
    for line in listing.splitlines():
        parts = line.split()
        if len(parts) >= 2 and not line.startswith(("List of devices", "*")):
            devices[parts[0]] = parts[1]
    return devices


def state_problem(serial: str, state: str) -> str:
    if state == "unauthorized":
        return (
            f"the phone {serial} has not allowed this computer: unlock it, tap Allow on the "
            f"'Allow USB debugging?' prompt (replug the cable if there is none), then {CHECK}"
        )
    if state == "offline":
        return (
            f"the phone {serial} is offline: replug the cable (a data cable, not a charging-only one) "
            f"or run `adb kill-server`, then {CHECK}"
        )
    return f"the phone {serial} is in state {state!r}, not ready: {CHECK}"


def choose_serial(devices: dict[str, str], serial: str = "") -> str:
    """The phone to use: the one named (or $ANDROID_SERIAL), else the only one connected."""
    serial = serial or os.environ.get(SERIAL_VARIABLE, "")
    if not devices:
        raise AdbError(
            "no Android phone is connected over adb: plug it in with a data USB cable, turn on "
            f"USB debugging (Settings > Developer options), then {CHECK}"
        )
    if serial:
        if serial not in devices:
            raise AdbError(
                f"no phone with serial {serial!r} is connected (connected: {', '.join(devices)}): "
                f"{CHECK} and set rig.serial"
            )
    elif len(devices) > 1:
        raise AdbError(f"several phones are connected ({', '.join(devices)}): pick one with rig.serial=SERIAL")
    else:
        serial = next(iter(devices))
    if devices[serial] != "device":
        raise AdbError(state_problem(serial, devices[serial]))
    return serial


LOST_SIGNS = (
    "no devices",
    "not found",
    "offline",
    "unauthorized",
    "device still authorizing",
    "closed",
    "connection reset",
    "broken pipe",
    "protocol fault",
)


@dataclass
class ScreenInfo:
    width: int
    height: int
    density: int  # dots per inch as Android reports it; 160 = one pixel per dp

    @property
    def dp(self) -> float:
        return self.density / 160.0


def parse_size(text: str) -> tuple[int, int]:
    """`wm size`: the override size when one is set, else the physical size."""
    found = dict(re.findall(r"(Physical|Override) size:\s*(\d+x\d+)", text))
    value = found.get("Override") or found.get("Physical")
    if not value:
        raise AdbError(f"the phone did not say its screen size (`adb shell wm size` printed {text.strip()!r})")
    width, height = (int(v) for v in value.split("x"))
    return width, height


def parse_density(text: str) -> int:
    found = dict(re.findall(r"(Physical|Override) density:\s*(\d+)", text))
    value = found.get("Override") or found.get("Physical")
    if not value:
        raise AdbError(f"the phone did not say its density (`adb shell wm density` printed {text.strip()!r})")
    return int(value)


class AdbDevice:
    """A connected phone. `run` raises DeviceLostError with a one-line message when it stops answering."""

    def __init__(self, adb: str = "adb", serial: str = "", timeout_s: float = 20.0):
        self.adb = find_adb(adb)
        self.timeout_s = timeout_s
        listing = self._call(["devices"], lost_means_gone=False).decode(errors="replace")
        self.serial = choose_serial(parse_devices(listing), serial)
        self.screen = ScreenInfo(*parse_size(self.shell("wm size")), parse_density(self.shell("wm density")))

    def _call(self, args: list[str], lost_means_gone: bool = True) -> bytes:
        command = [self.adb] + (["-s", self.serial] if lost_means_gone else []) + args
        try:
            done = subprocess.run(command, capture_output=True, timeout=self.timeout_s)
        except subprocess.TimeoutExpired:
            raise DeviceLostError(
                f"the phone {getattr(self, 'serial', '')} did not answer `adb {' '.join(args)}` "
                f"within {self.timeout_s:g} s: wake and unlock it, check the cable and "
                f"{CHECK}"
            ) from None
        except OSError as error:
            raise AdbError(f"cannot run {self.adb}: {error}; check the adb install") from None
        if done.returncode != 0:
            message = (done.stderr or done.stdout).decode(errors="replace").strip().splitlines()
            first = message[0] if message else f"exit status {done.returncode}"
            if lost_means_gone and any(sign in first.lower() for sign in LOST_SIGNS):
                raise DeviceLostError(
                    f"lost the phone {self.serial} over adb ({first}): check the cable, "
                    f"unlock the phone and {CHECK}; the steps so far are saved"
                )
            raise AdbError(f"`adb {' '.join(args)}` failed: {first}")
        return done.stdout

    def shell(self, command: str) -> str:
        """Run one command line in the phone's shell (adb passes it to `sh -c` there)."""
        return self._call(["shell", command]).decode(errors="replace")

    def screencap_png(self) -> bytes:
        data = self._call(["exec-out", "screencap", "-p"])
        if not data.startswith(b"\x89PNG"):
            raise DeviceLostError(
                f"the phone {self.serial} sent no picture for `screencap -p` ({len(data)} bytes): unlock it and {CHECK}"
            )
        return data

    def close(self) -> None:
        pass


def shared_device(session, adb: str = "", serial: str = "", timeout_s: float = 0.0) -> AdbDevice:
    """The one AdbDevice the camera and the actuator of a run share. A plugin's own setting wins,
    then the config's `rig:` section (`+rig=adb rig.serial=...`), then adb's defaults."""
    rig = dict(getattr(session, "rig", None) or {})
    adb = adb or str(rig.get("adb") or "adb")
    serial = serial or str(rig.get("serial") or "")
    timeout_s = timeout_s or float(rig.get("timeout_s") or 20.0)

    def connect() -> AdbDevice:
        return AdbDevice(adb, serial, timeout_s)

    if session is None:
        return connect()
    device: AdbDevice = session.shared(f"adb:{serial}", connect)
    return device
