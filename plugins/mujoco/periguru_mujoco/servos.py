"""Hobby servos fall short of their commands: each move lands within about +-1 degree of where it was
sent (repeatability), and a servo that turns around first takes up its gear backlash. Applied to a
trajectory's keyframes, so the arm's physics follows what the servos really do."""

from __future__ import annotations

import math

import numpy as np

from periguru.rig.trajectory import Keyframe, Trajectory


class ServoErrors:
    def __init__(self, joints: int, repeatability_deg: float, backlash_deg: float, seed: int = 0):
        self.sigma = math.radians(repeatability_deg) / 3  # a spec's +- is a near-worst case: 3 sigma
        self.half_backlash = math.radians(backlash_deg) / 2
        self.direction = np.zeros(joints)
        self.rng = np.random.default_rng(seed)
        self.error = np.zeros(joints)

    def perturb(self, trajectory: Trajectory) -> Trajectory:
        frames = trajectory.keyframes
        out = [Keyframe(frames[0].t, frames[0].q + self.error + self._lag(), frames[0].label)]
        for previous, frame in zip(frames, frames[1:]):
            delta = frame.q - previous.q
            turning = np.abs(delta) > 1e-6
            self.direction = np.where(turning, np.sign(delta), self.direction)
            if not frame.hold_error:
                self.error = self.rng.normal(0.0, self.sigma, self.error.shape) if self.sigma > 0 else self.error * 0
            out.append(Keyframe(frame.t, frame.q + self.error + self._lag(), frame.label, frame.hold_error))
        return Trajectory(out)

    def _lag(self) -> np.ndarray:
        """The backlash: the output shaft stays behind the command, on the side it came from."""
        return -self.direction * self.half_backlash
