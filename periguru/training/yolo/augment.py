"""The paper's augmentations of training screens, as a camera would change them: colour (uneven light,
a glare spot, brightness and contrast, a colour cast, blur, sensor noise) and shape (a small
rotation, scale and perspective, boxes moved with the pixels). `--augment` picks none, shape,
colour or shape+colour (the paper's Table II rows). Apart from them, `jitter` shifts and scales the
letterboxed content a little (a rectified camera frame or another padding does not sit on the
training screens' pixel grid).

A warped element is labelled by its upright box: centred where its centre went, as wide and tall as
the warp stretches it there with the rotation and shear taken out (not the bounding box of its turned corners,
which is looser than the content: 3 degrees make a 176 x 53 px text line's box 9 px taller). The
screens the detector sees are upright (a rectified camera frame is), so those are the boxes it should
learn.

    image, labels = augmented(image, labels, {"shape", "colour"}, random.Random(0), jitter=0.5)
"""

from __future__ import annotations

import random

import cv2
import numpy as np

from ...perception.yolo.letterbox import PAD_VALUE

CHOICES = ("none", "shape", "colour", "shape+colour")
MAX_ROTATION_DEG = 3.0
MAX_CORNER_SHIFT = 0.035  # of the side, each corner on its own (perspective)
MIN_KEPT = 0.45  # a box keeps its label when this share of it is still in the picture
MAX_SHIFT = 10  # input pixels the jitter moves the content, each way
JITTER_SCALE = (0.92, 1.06)  # the jitter's scale about the top-left corner (where the letterbox puts it)


def parse_augment(choice: str) -> frozenset[str]:
    if choice not in CHOICES:
        raise ValueError(f"--augment must be one of {', '.join(CHOICES)}, got {choice!r}")
    return frozenset() if choice == "none" else frozenset(choice.split("+"))


def shape_transform(width: int, height: int, rng: random.Random) -> np.ndarray:
    """A 3x3 homography: rotation and scale about the centre, then each corner nudged."""
    angle = np.deg2rad(rng.uniform(-MAX_ROTATION_DEG, MAX_ROTATION_DEG))
    scale = rng.uniform(0.9, 1.04)
    cx, cy = width / 2, height / 2
    corners = np.float32([[0, 0], [width, 0], [width, height], [0, height]])
    c, s = np.cos(angle) * scale, np.sin(angle) * scale
    moved = np.stack(
        [
            cx + c * (corners[:, 0] - cx) - s * (corners[:, 1] - cy),
            cy + s * (corners[:, 0] - cx) + c * (corners[:, 1] - cy),
        ],
        1,
    )
    moved += np.float32(
        [
            [rng.uniform(-1, 1) * MAX_CORNER_SHIFT * width, rng.uniform(-1, 1) * MAX_CORNER_SHIFT * height]
            for _ in range(4)
        ]
    )
    return cv2.getPerspectiveTransform(corners, moved.astype(np.float32))


def jitter_transform(rng: random.Random) -> np.ndarray:
    """A 3x3 shift by up to MAX_SHIFT pixels, half the time with a scale about the top-left corner too."""
    scale = rng.uniform(*JITTER_SCALE) if rng.random() < 0.5 else 1.0
    dx, dy = rng.randint(-MAX_SHIFT, MAX_SHIFT), rng.randint(-MAX_SHIFT, MAX_SHIFT)
    return np.float64([[scale, 0, dx], [0, scale, dy], [0, 0, 1]])


def _upright_stretch(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(n, 2, 2): the homography's local linear map at each point with its rotation taken out (the
    symmetric factor S of its polar decomposition J = R S)."""
    h = np.asarray(matrix, np.float64)
    x, y = points[:, 0], points[:, 1]
    w = h[2, 0] * x + h[2, 1] * y + h[2, 2]
    u = (h[0, 0] * x + h[0, 1] * y + h[0, 2]) / w
    v = (h[1, 0] * x + h[1, 1] * y + h[1, 2]) / w
    jac = np.empty((len(points), 2, 2))
    jac[:, 0, 0], jac[:, 0, 1] = (h[0, 0] - u * h[2, 0]) / w, (h[0, 1] - u * h[2, 1]) / w
    jac[:, 1, 0], jac[:, 1, 1] = (h[1, 0] - v * h[2, 0]) / w, (h[1, 1] - v * h[2, 1]) / w
    left, sigma, right = np.linalg.svd(jac)
    return np.einsum("nji,nj,njk->nik", right, sigma, right)


def moved_labels(labels: np.ndarray, matrix: np.ndarray, width: int, height: int) -> np.ndarray:
    """Each (class, x0, y0, x1, y1) box moved by `matrix` as its upright box (the module's docstring),
    clipped to the picture; boxes mostly pushed out of it are dropped."""
    if not len(labels):
        return labels
    centre = (labels[:, 1:3] + labels[:, 3:5]) / 2
    half = (labels[:, 3:5] - labels[:, 1:3]) / 2
    moved = cv2.perspectiveTransform(centre.reshape(-1, 1, 2).astype(np.float64), matrix).reshape(-1, 2)
    stretch = _upright_stretch(matrix, centre.astype(np.float64))
    reach = np.stack((stretch[:, 0, 0], stretch[:, 1, 1]), 1) * half  # shear left out: the box keeps the ink's area
    lo, hi = moved - reach, moved + reach
    full = np.prod(hi - lo, 1)
    lo_c, hi_c = np.clip(lo, 0, [width, height]), np.clip(hi, 0, [width, height])
    kept_area = np.prod(np.maximum(hi_c - lo_c, 0), 1)
    keep = (kept_area >= MIN_KEPT * np.maximum(full, 1e-6)) & ((hi_c - lo_c) >= 2).all(1)
    out = np.column_stack((labels[:, 0], lo_c, hi_c)).astype(np.float32)
    return out[keep]


def warped(image: np.ndarray, labels: np.ndarray, matrix: np.ndarray, rng: random.Random, border: int | None = None):
    """The picture through `matrix` and its moved labels; the uncovered border `border`, else by
    chance the letterbox's grey or dark."""
    height, width = image.shape[:2]
    if border is None:
        border = PAD_VALUE if rng.random() < 0.5 else rng.randint(0, 60)
    out = cv2.warpPerspective(image, matrix, (width, height), flags=cv2.INTER_LINEAR, borderValue=(border,) * 3)
    return out, moved_labels(labels, matrix, width, height)


def shape_augmented(image: np.ndarray, labels: np.ndarray, rng: random.Random):
    height, width = image.shape[:2]
    return warped(image, labels, shape_transform(width, height, rng), rng)


def _light_field(width: int, height: int, rng: random.Random) -> np.ndarray:
    """Uneven light and perhaps a glare spot, as a gain per pixel (drawn at 1/8 size, scaled up)."""
    w, h = max(2, width // 8), max(2, height // 8)
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    angle = rng.uniform(0, 2 * np.pi)
    t = xs * np.cos(angle) + ys * np.sin(angle)
    t = (t - t.min()) / max(float(np.ptp(t)), 1e-6)
    dim, bright = rng.uniform(0.55, 1.0), rng.uniform(0.9, 1.25)
    gain = dim + (bright - dim) * t
    if rng.random() < 0.35:  # a glare spot
        gx, gy, r = rng.uniform(0, w), rng.uniform(0, h), rng.uniform(0.15, 0.5) * w
        gain += rng.uniform(0.15, 0.45) * np.exp(-((xs - gx) ** 2 + (ys - gy) ** 2) / (r * r))
    return cv2.resize(gain, (width, height), interpolation=cv2.INTER_LINEAR)


def colour_augmented(image: np.ndarray, rng: random.Random) -> np.ndarray:
    height, width = image.shape[:2]
    out = image.astype(np.float32) * _light_field(width, height, rng)[..., None]
    gain, bias = rng.uniform(0.7, 1.2), rng.uniform(-25, 25)
    balance = np.float32([rng.uniform(0.9, 1.1) for _ in range(3)])  # white balance
    out = ((out - 128) * gain + 128 + bias) * balance
    if rng.random() < 0.5:
        out = cv2.GaussianBlur(out, (0, 0), rng.uniform(0.4, 1.3))
    if rng.random() < 0.7:  # sensor noise
        noise = np.empty_like(out)
        cv2.setRNGSeed(rng.randrange(1 << 30))
        cv2.randn(noise, 0.0, rng.uniform(2, 10))
        out += noise
    return np.clip(out, 0, 255).astype(np.uint8)


def augmented(
    image: np.ndarray,
    labels: np.ndarray,
    kinds: frozenset[str],
    rng: random.Random,
    chance: float = 0.8,
    jitter: float = 0.0,
):
    """(image, labels) changed by each of `kinds` with probability `chance`, and moved by the jitter
    with probability `jitter` (one warp for both); the input is not modified."""
    height, width = image.shape[:2]
    matrix = None
    if "shape" in kinds and rng.random() < chance:
        matrix = shape_transform(width, height, rng)
    if jitter and rng.random() < jitter:
        shift = jitter_transform(rng)
        matrix = shift if matrix is None else shift @ matrix
    if matrix is not None:
        image, labels = warped(image, labels, matrix, rng)
    if "colour" in kinds and rng.random() < chance:
        image = colour_augmented(image, rng)
    return image, labels
