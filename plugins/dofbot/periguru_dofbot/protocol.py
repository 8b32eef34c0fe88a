"""The DOFBOT's servo bus, as Yahboom's Arm_Lib speaks it (I2C address 0x15 on the expansion board).

Angles are Arm_Lib's: degrees, 90 = the arm standing straight up, servos 1-4 and 6 turn 0..180,
servo 5 (wrist roll) 0..270. Arm_Lib writes servos 2, 3 and 4 mirrored (180 - angle) and turns an
angle into a pulse position: 900..3100 for 0..180 degrees (380..3700 for 0..270 on servo 5), sent
high byte first with the move time in milliseconds:

- one servo:  register 0x10 + id, [pos_hi, pos_lo, time_hi, time_lo]
- six servos: register 0x1E, [time_hi, time_lo]; then register 0x1D, [pos1_hi, pos1_lo, ... pos6_lo]
- torque:     register 0x1A, [1 on | 0 off]
"""

from __future__ import annotations

ADDRESS = 0x15
SERVOS = 6
REG_ONE = 0x10
REG_SIX_TIME = 0x1E
REG_SIX = 0x1D
REG_TORQUE = 0x1A
MIRRORED = (2, 3, 4)
MAX_TIME_MS = 0xFFFF


def servo_range(servo: int) -> tuple[float, float]:
    return (0.0, 270.0) if servo == 5 else (0.0, 180.0)


def position(servo: int, angle: float) -> int:
    lo, hi = servo_range(servo)
    if not lo <= angle <= hi:
        raise ValueError(f"servo {servo} turns {lo:.0f}..{hi:.0f} degrees, not {angle:.1f}")
    if servo in MIRRORED:
        angle = 180.0 - angle
    if servo == 5:
        return int((3700 - 380) * angle / 270 + 380)
    return int((3100 - 900) * angle / 180 + 900)


def angle_of(servo: int, pos: int) -> float:
    """The inverse of `position` (to a pulse step, about 0.08 degrees)."""
    angle = 270 * (pos - 380) / (3700 - 380) if servo == 5 else 180 * (pos - 900) / (3100 - 900)
    return 180.0 - angle if servo in MIRRORED else angle


def split(value: int) -> list[int]:
    return [(value >> 8) & 0xFF, value & 0xFF]


def write_six(angles: list[float], time_ms: int) -> list[tuple[int, list[int]]]:
    """The two block writes that move all six servos to `angles` in `time_ms`."""
    if len(angles) != SERVOS:
        raise ValueError(f"the DOFBOT has {SERVOS} servos, not {len(angles)}")
    time_ms = max(0, min(MAX_TIME_MS, int(round(time_ms))))
    data: list[int] = []
    for servo, angle in enumerate(angles, start=1):
        data += split(position(servo, angle))
    return [(REG_SIX_TIME, split(time_ms)), (REG_SIX, data)]


def torque(on: bool) -> tuple[int, list[int]]:
    return REG_TORQUE, [1 if on else 0]
