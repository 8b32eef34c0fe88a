"""A FAKE servo bus for tests: no arm, no I2C. It decodes and records every command the driver
sends (as the DOFBOT's board would read the Arm_Lib registers), keeps a virtual clock that the
driver's waits advance, and fails the test on any command outside the servos' ranges or faster
than the speed limit."""

from __future__ import annotations

from dataclasses import dataclass, field

from periguru_dofbot.protocol import REG_SIX, REG_SIX_TIME, REG_TORQUE, SERVOS, angle_of, servo_range


@dataclass
class Command:
    t: float  # virtual time it was sent
    angles: list[float]  # Arm_Lib degrees, servos 1..6
    time_ms: int


@dataclass
class FakeServoBus:
    max_speed_dps: float = 150.0
    clock: float = 0.0
    commands: list[Command] = field(default_factory=list)
    torque: bool = False
    pending_time_ms: int | None = None
    on_wait: object = None  # called with the virtual time at every wait (a test's trigger)

    def write(self, register: int, data: list[int]) -> None:
        if register == REG_TORQUE:
            self.torque = bool(data[0])
        elif register == REG_SIX_TIME:
            assert len(data) == 2
            self.pending_time_ms = data[0] << 8 | data[1]
        elif register == REG_SIX:
            assert len(data) == 2 * SERVOS and self.pending_time_ms is not None, "six positions after their time"
            angles = [angle_of(i + 1, data[2 * i] << 8 | data[2 * i + 1]) for i in range(SERVOS)]
            for servo, angle in enumerate(angles, start=1):
                lo, hi = servo_range(servo)
                assert lo - 0.1 <= angle <= hi + 0.1, f"servo {servo} sent to {angle:.1f} deg"
            if self.commands:
                turn = max(abs(a - b) for a, b in zip(angles[:5], self.commands[-1].angles[:5]))
                assert turn <= self.max_speed_dps * max(self.pending_time_ms, 1) / 1000 + 0.2, (
                    f"{turn:.1f} deg in {self.pending_time_ms} ms is faster than {self.max_speed_dps} deg/s"
                )
            self.commands.append(Command(self.clock, angles, self.pending_time_ms))
            self.pending_time_ms = None
        else:
            raise AssertionError(f"unexpected register {register:#x}")

    def wait(self, seconds: float) -> None:
        self.clock += seconds
        if self.on_wait:
            self.on_wait(self.clock)

    def now(self) -> float:
        return self.clock
