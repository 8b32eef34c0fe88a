"""Sub-pixel screen edges: across each side of a rough quad, the screen's edge is the outermost
bright-to-dark step (screen to bezel) before the darkest point (the bezel);
a robust line through those steps, and the corners where neighbouring lines meet (as the paper's
Hough lines, with no clicked corners). Outermost, because the rough quad of a dark-themed screen
stops short where dark content (a navigation bar) meets the bezel."""

from __future__ import annotations

import cv2
import numpy as np

STEP_PX = 0.5
ACROSS_PX = (-2.0, -1.0, 0.0, 1.0, 2.0)  # each profile is averaged over this run along the side
MIN_POINTS = 8
MIN_EDGE_SEEN = 0.6  # a side's edge is trusted where it shows along this share of the side
WINDOW_PX = 4.0  # each profile's step is looked for this close to the side's mean edge (the rough side's tilt)
MIN_STEP = 0.5  # grey levels per pixel, after smoothing: weaker steps in one profile are noise, not an edge
DARK_BAND = 0.35  # grey levels: as dark as the bezel
MIN_MEAN_STEP = 0.2  # the same in a side's mean profile (hundreds of samples: a dark bar against the bezel)


def _profiles(
    gray: np.ndarray, base: np.ndarray, along: np.ndarray, outward: np.ndarray, offsets: np.ndarray
) -> np.ndarray:
    across = np.array(ACROSS_PX)
    samples = base[:, None, None, :] + across[None, :, None, None] * along + offsets[None, None, :, None] * outward
    count = len(base)
    flat = samples.reshape(count * len(across), len(offsets), 2).astype(np.float32)
    values = cv2.remap(gray, flat[..., 0], flat[..., 1], cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    profile = values.reshape(count, len(across), len(offsets)).mean(axis=1)
    return cv2.GaussianBlur(profile, (0, 0), sigmaX=1.5, sigmaY=0.01)


def _peak(drop: np.ndarray, k: int) -> float:
    """Sub-sample position of the peak at k (a parabola through it and its neighbours)."""
    left, middle, right = drop[k - 1], drop[k], drop[k + 1]
    curvature = left - 2 * middle + right
    return float(np.clip(0.5 * (left - right) / curvature, -1, 1)) if curvature < 0 else 0.0


def _edge_index(profile: np.ndarray, drop: np.ndarray, min_step: float) -> int | None:
    """The outermost falling step of at least `min_step` before the bezel: the outermost point as
    dark as the darkest (within DARK_BAND), so that a dark bar inside the screen, a shade brighter
    than the bezel, is not taken for it."""
    inner = profile[1:-1]
    darkest = int(np.nonzero(inner <= inner.min() + DARK_BAND)[0][-1])
    inside = drop[: darkest + 1]
    if len(inside) < 3:
        return None
    peaks = np.nonzero((inside[1:-1] >= min_step) & (inside[1:-1] >= inside[:-2]) & (inside[1:-1] > inside[2:]))[0] + 1
    return int(peaks[-1]) if len(peaks) else None


def _side_points(gray: np.ndarray, start: np.ndarray, end: np.ndarray, inward: float, outward: float) -> np.ndarray:
    """Edge points along one side: where the side's mean profile puts the edge, then each profile's
    own strongest step near there (none where a profile shows no step)."""
    direction = end - start
    length = float(np.linalg.norm(direction))
    along = direction / length
    normal = np.array([along[1], -along[0]])  # outward, for clockwise corners on an image whose y points down
    count = int(np.clip(length / 4, MIN_POINTS, 80))
    positions = np.linspace(0.12, 0.88, count)
    offsets = np.arange(-inward, outward + STEP_PX / 2, STEP_PX)
    base = start[None, :] + positions[:, None] * direction[None, :]
    profile = _profiles(gray, base, along, normal, offsets)
    drop = -(profile[:, 2:] - profile[:, :-2]) / (2 * STEP_PX)
    mean_drop = drop.mean(axis=0)
    mean_edge = _edge_index(profile.mean(axis=0), mean_drop, MIN_MEAN_STEP)
    if mean_edge is None:
        return np.zeros((0, 2))
    half = int(WINDOW_PX / STEP_PX)
    window = slice(max(1, mean_edge - half), min(drop.shape[1] - 1, mean_edge + half + 1))
    points = []
    for row in range(count):
        k = window.start + int(np.argmax(drop[row, window]))
        if drop[row, k] >= MIN_STEP:
            points.append(base[row] + (offsets[k + 1] + _peak(drop[row], k) * STEP_PX) * normal)
    return np.array(points).reshape(-1, 2)


def _intersection(line_a, line_b) -> np.ndarray | None:
    (dxa, dya, xa, ya), (dxb, dyb, xb, yb) = line_a, line_b
    matrix = np.array([[dxa, -dxb], [dya, -dyb]])
    if abs(np.linalg.det(matrix)) < 1e-6:
        return None
    ta, _ = np.linalg.solve(matrix, np.array([xb - xa, yb - ya]))
    return np.array([xa + ta * dxa, ya + ta * dya])


def refine_quad(gray: np.ndarray, corners: np.ndarray, inward: float, outward: float) -> tuple[np.ndarray, np.ndarray]:
    """Corners (clockwise) moved onto the screen's edges in `gray` (float32), searching `inward` and
    `outward` px across each side of the rough quad, and the share of each side along which the edge
    was seen (side i runs from corner i to i + 1; a side seen nowhere keeps its rough line)."""
    lines, seen = [], []
    for i in range(4):
        start, end = corners[i], corners[(i + 1) % 4]
        points = _side_points(gray, start, end, inward, outward)
        seen.append(len(points) / np.clip(np.linalg.norm(end - start) / 4, MIN_POINTS, 80))
        if len(points) >= MIN_POINTS:
            dx, dy, x, y = cv2.fitLine(points.astype(np.float32), cv2.DIST_HUBER, 0, 0.01, 0.01).ravel()
            lines.append((float(dx), float(dy), float(x), float(y)))
        else:
            d = (end - start) / np.linalg.norm(end - start)
            lines.append((d[0], d[1], start[0], start[1]))
    refined = []
    for i in range(4):
        point = _intersection(lines[i - 1], lines[i])
        if point is None or np.linalg.norm(point - corners[i]) > 3 * max(inward, outward):
            return corners, np.zeros(4)
        refined.append(point)
    return np.array(refined), np.array(seen)
