"""Rectifier `identity`: the frame already is the screenshot (the simulated phone's own pixels)."""

from __future__ import annotations

import numpy as np

from .. import hookimpl
from ..perception.image_checks import checked_image
from ..screen import Frame


class IdentityRectifier:
    def rectify(self, frame: Frame) -> np.ndarray:
        return checked_image(frame.image)


@hookimpl
def register_rectifiers(register):
    register("identity", IdentityRectifier)
