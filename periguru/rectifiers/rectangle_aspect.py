"""A rectangle's true width/height from its four image corners (Zhang & He, "Whiteboard scanning
and image enhancement", 2007): the focal length is solved from the perspective itself, with the
principal point at the image centre. That needs both pairs of opposite sides to converge; a camera
tilted about one of the rectangle's axes only (the rig's usual view: over the phone's bottom edge)
leaves the focal length free, and then the given one, else a prior of the frame's long side
(a 53° field of view), is used."""

from __future__ import annotations

import numpy as np

MIN_CONVERGENCE = 0.03  # relative depth change along both sides below which the focal length is not solved


def rectangle_aspect(corners: np.ndarray, frame_size: tuple[int, int], focal_px: float = 0.0) -> float:
    """Width / height of the rectangle whose top-left, top-right, bottom-right, bottom-left corners
    the camera saw at `corners` (4×2 frame px); `focal_px` if known, else 0 to estimate it."""
    u0, v0 = frame_size[0] / 2.0, frame_size[1] / 2.0
    top_left, top_right, bottom_right, bottom_left = (np.array([x, y, 1.0]) for x, y in corners)
    m1, m2, m3, m4 = top_left, top_right, bottom_left, bottom_right
    k2 = np.dot(np.cross(m1, m4), m3) / np.dot(np.cross(m2, m4), m3)
    k3 = np.dot(np.cross(m1, m4), m2) / np.dot(np.cross(m3, m4), m2)
    n2, n3 = k2 * m2 - m1, k3 * m3 - m1
    focal_sq = focal_px**2
    if focal_sq <= 0:
        focal_sq = float(max(frame_size)) ** 2
        if min(abs(n2[2]), abs(n3[2])) > MIN_CONVERGENCE:
            solved = -(
                (n2[0] * n3[0] - (n2[0] * n3[2] + n2[2] * n3[0]) * u0 + n2[2] * n3[2] * u0 * u0)
                + (n2[1] * n3[1] - (n2[1] * n3[2] + n2[2] * n3[1]) * v0 + n2[2] * n3[2] * v0 * v0)
            ) / (n2[2] * n3[2])
            diagonal = float(np.hypot(*frame_size))
            if np.isfinite(solved) and (0.2 * diagonal) ** 2 < solved < (10 * diagonal) ** 2:
                focal_sq = solved
    inverse = np.linalg.inv(np.array([[np.sqrt(focal_sq), 0, u0], [0, np.sqrt(focal_sq), v0], [0, 0, 1]]))
    a, b = inverse @ n2, inverse @ n3
    return float(np.sqrt(np.dot(a, a) / np.dot(b, b)))
