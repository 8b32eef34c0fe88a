"""The servo bus the arm is driven through: Linux's i2c-dev (no extra library), one block write per
command. `open_bus` says in one line what to check when the bus or the arm is not there."""

from __future__ import annotations

import errno
import os
import time
from typing import Protocol

from periguru.errors import HardwareError

I2C_SLAVE = 0x0703  # ioctl: talk to this address from now on


class ServoBus(Protocol):
    def write(self, register: int, data: list[int]) -> None: ...

    def wait(self, seconds: float) -> None: ...

    def now(self) -> float: ...


class BusError(HardwareError):
    """The arm's bus is missing, not allowed, or the arm does not answer on it."""


def check_it(device: str, address: int) -> str:
    return (
        f"check the expansion board's cable and the arm's own power switch; `i2cdetect -y "
        f"{device.rsplit('-', 1)[-1]}` should show {address:#04x}"
    )


class I2cBus:
    def __init__(self, device: str = "/dev/i2c-1", address: int = 0x15):
        import fcntl

        self.device, self.address = device, address
        if not os.path.exists(device):
            raise BusError(
                f"the arm's servo bus {device} is not there: turn I2C on (Raspberry Pi: sudo raspi-config > "
                f"Interface Options > I2C; Jetson: it is on), or name the bus with rig.i2c_device=...; "
                f"{check_it(device, address)}"
            )
        try:
            self.fd = os.open(device, os.O_RDWR)
        except PermissionError:
            raise BusError(
                f"this user may not open {device}: add yourself to the i2c group "
                "(sudo usermod -aG i2c $USER, then log in again)"
            ) from None
        except OSError as error:
            raise BusError(
                f"cannot open the arm's servo bus {device}: {error.strerror}; {check_it(device, address)}"
            ) from None
        fcntl.ioctl(self.fd, I2C_SLAVE, address)

    def write(self, register: int, data: list[int]) -> None:
        try:
            os.write(self.fd, bytes([register, *data]))
        except OSError as error:
            if error.errno in (errno.EREMOTEIO, errno.ENXIO, errno.EIO):
                raise BusError(
                    f"the arm does not answer at {self.address:#04x} on {self.device}: is it switched on? "
                    f"{check_it(self.device, self.address)}"
                ) from None
            raise BusError(f"writing to the arm on {self.device} failed: {error.strerror}") from None

    def wait(self, seconds: float) -> None:
        time.sleep(max(0.0, seconds))

    def now(self) -> float:
        return time.monotonic()

    def close(self) -> None:
        os.close(self.fd)


def open_bus(device: str = "/dev/i2c-1", address: int = 0x15) -> ServoBus:
    return I2cBus(device, address)
