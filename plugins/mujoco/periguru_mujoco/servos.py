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
        self.slack = np.zeros(joints)  # where each output shaft sits in its dead band, relative to the command
        self.rng = np.random.default_rng(seed)
        self.error = np.zeros(joints)

    def perturb(self, trajectory: Trajectory) -> Trajectory:
        frames = trajectory.keyframes
        out = [Keyframe(frames[0].t, frames[0].q + self.error + self.slack, frames[0].label)]
        for previous, frame in zip(frames, frames[1:]):
            self._take_up(previous.q, frame.q)
            if not frame.hold_error:
                self.error = self.rng.normal(0.0, self.sigma, self.error.shape) if self.sigma > 0 else self.error * 0
            out.append(Keyframe(frame.t, frame.q + self.error + self.slack, frame.label, frame.hold_error))
        return Trajectory(out)

    def _take_up(self, q_from: np.ndarray, q_to: np.ndarray) -> None:
        """The backlash as a dead band: the output shaft stays where it was until the gear on the
        command's side has crossed the band and pushes it, then trails the command by half the band
        on the side it came from (a servo that turns around stands still for the first full band)."""
        shaft = q_from + self.slack
        shaft = np.clip(shaft, q_to - self.half_backlash, q_to + self.half_backlash)
        self.slack = shaft - q_to
