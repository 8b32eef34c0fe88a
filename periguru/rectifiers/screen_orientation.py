"""Which end of a screen quad is the phone's top. A quad found with no markers could be any of four
turns; the long sides are the phone's sides, and the rule `top` says which short side is the top:
the one nearer the image's top (image_top, the default: the phone lies with its top away from a
camera that stands over its bottom edge), bottom, left or right."""

from __future__ import annotations

import numpy as np

from ..errors import RectifyError

TOP_RULES = ("image_top", "image_bottom", "image_left", "image_right")
_TOWARDS = {"image_top": (0, -1), "image_bottom": (0, 1), "image_left": (-1, 0), "image_right": (1, 0)}
MIN_SEPARATION = 0.3  # the two short sides' midpoints differ by this share of the long side along the rule


def check_top_rule(top: str) -> str:
    if top not in TOP_RULES:
        raise ValueError(f"top must be one of {', '.join(TOP_RULES)}, not {top!r}")
    return top


def orient(corners: np.ndarray, top: str, sides: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Clockwise corners, rolled so that they start at the screen's top-left, and `sides` (a value
    per side, side i from corner i to i + 1) rolled alike: top, right, bottom, left."""
    lengths = np.linalg.norm(corners - np.roll(corners, -1, axis=0), axis=1)
    first_short = 0 if lengths[0] + lengths[2] < lengths[1] + lengths[3] else 1
    towards = np.array(_TOWARDS[top], np.float64)
    scores = []
    for side in (first_short, first_short + 2):
        middle = (corners[side] + corners[(side + 1) % 4]) / 2
        scores.append(float(middle @ towards))
    long_side = float(max(lengths[1 - first_short], lengths[3 - first_short]))
    if abs(scores[0] - scores[1]) < MIN_SEPARATION * long_side:
        direction = top.removeprefix("image_")
        raise RectifyError(
            f"cannot tell which end of the screen is the phone's top: the phone lies across "
            f"the {direction} of the camera's view, and the rule is that its top is the end "
            f"nearer the image's {direction}; turn the phone so its long side points that way, "
            f"or set rectifier.top (image_top, image_bottom, image_left, image_right)",
            "orientation",
        )
    top_side = first_short if scores[0] > scores[1] else first_short + 2
    return np.roll(corners, -top_side, axis=0), np.roll(sides, -top_side)
