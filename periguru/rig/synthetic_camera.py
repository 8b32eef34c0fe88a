"""Synthetic camera frames of the phone in its case, for testing and measuring rectifiers without a
renderer: a pinhole camera at a chosen pose looks at the table, the holder plate with its ArUco
markers (as PhoneCase draws them), the phone's dark body and its screen (any screenshot); then
uneven light, a glare spot, blur and sensor noise. The true screen corners come with each frame.

World coordinates are millimetres on the table from the screen's top-left corner: x to the
screen's right, y to its bottom, z into the table (the camera is at negative z)."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from .phone_case import PhoneCase

SHEET_PX_PER_MM = 8.0
BEZEL_MM = (3.0, 7.0)  # the phone's body beyond the glass: sides, top and bottom
BODY_CORNER_MM = 8.0
BODY_RGB = (16, 16, 18)
GLARE_PEAK = 400.0  # grey levels a glare spot adds at its centre: it clips


@dataclass(frozen=True)
class CameraPose:
    """`tilt_deg`: from straight down, the camera leaning out over the phone's bottom edge (so the
    phone's top is the far side); `yaw_deg`: the phone turned on the table, counter-clockwise as the
    camera sees it (90: its top at the image's right); `roll_deg`: the camera turned about its axis;
    `shift_mm`: where the camera aims, from the screen's centre."""

    distance_mm: float = 380.0
    tilt_deg: float = 20.0
    yaw_deg: float = 0.0
    roll_deg: float = 0.0
    shift_mm: tuple[float, float] = (0.0, 0.0)
    focal_px: float = 1500.0
    size: tuple[int, int] = (1920, 1080)

    def rotation_and_centre(self, case: PhoneCase) -> tuple[np.ndarray, np.ndarray]:
        target = np.array(
            [case.screen_width_mm / 2 + self.shift_mm[0], case.screen_height_mm / 2 + self.shift_mm[1], 0.0]
        )
        tilt, yaw, roll = np.radians([self.tilt_deg, self.yaw_deg, self.roll_deg])
        spin = np.array([[np.cos(yaw), np.sin(yaw), 0], [-np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
        centre = target + spin @ (self.distance_mm * np.array([0.0, np.sin(tilt), -np.cos(tilt)]))
        forward = (target - centre) / self.distance_mm
        down_hint = spin @ np.array([0.0, 1.0, 0.0])
        right = np.cross(down_hint, forward)
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        right, down = np.cos(roll) * right + np.sin(roll) * down, -np.sin(roll) * right + np.cos(roll) * down
        return np.stack([right, down, forward]), centre

    @property
    def intrinsics(self) -> np.ndarray:
        width, height = self.size
        return np.array([[self.focal_px, 0, width / 2], [0, self.focal_px, height / 2], [0, 0, 1]])

    def table_homography(self, case: PhoneCase) -> np.ndarray:
        """Table millimetres (x, y, 1) → frame pixels."""
        rotation, centre = self.rotation_and_centre(case)
        translation = -rotation @ centre
        return self.intrinsics @ np.column_stack([rotation[:, 0], rotation[:, 1], translation])


@dataclass(frozen=True)
class Lighting:
    """`exposure`: the brightest the scene gets (1: white paper at 255); `falloff`: the share of
    light lost from one side of the frame to the other, along `falloff_deg`; `glare`: a saturating
    reflection at (x, y, radius) as shares of the frame's width, height and width, or None;
    `noise`: sensor noise (σ, grey levels); `blur`: defocus (σ, px)."""

    exposure: float = 0.92
    falloff: float = 0.25
    falloff_deg: float = 30.0
    glare: tuple[float, float, float] | None = None
    noise: float = 2.0
    blur: float = 0.7


@dataclass
class SyntheticFrame:
    image: np.ndarray  # RGB uint8
    screen_corners: np.ndarray  # the screen's top-left, top-right, bottom-right, bottom-left, frame px
    screen_homography: np.ndarray  # screenshot px (pixel corners) → frame px


def _gaussian_noise(shape: tuple[int, ...], sigma: float, rng: np.random.Generator) -> np.ndarray:
    cv2.setRNGSeed(int(rng.integers(2**31)))
    noise = np.empty(shape, np.float32)
    cv2.randn(noise, 0.0, sigma)
    return noise


def _table(size: tuple[int, int], rng: np.random.Generator) -> np.ndarray:
    width, height = size
    coarse = cv2.resize(rng.normal(0, 1, (9, 16)).astype(np.float32), (width, height), interpolation=cv2.INTER_CUBIC)
    grain = cv2.GaussianBlur(_gaussian_noise((height, width), 1.0, rng), (0, 0), 2.0)
    shade = cv2.merge([1.0 + 0.08 * coarse + 0.05 * grain] * 3)
    base = rng.choice([(150, 118, 84), (128, 128, 124), (176, 166, 150)])
    return cv2.multiply(shade, tuple(float(v) for v in base) + (0.0,))


def _plate(case: PhoneCase, markers: bool) -> tuple[np.ndarray, np.ndarray, tuple[float, float]]:
    """The holder plate (if `markers`) and the phone's body, in table mm at SHEET_PX_PER_MM, with the
    plate's coverage and its top-left corner in mm."""
    s = SHEET_PX_PER_MM
    side, end = BEZEL_MM
    if markers:
        left, top, _, _ = case.sheet_extent_mm()
        grey = case.marker_sheet(s)
        image = np.repeat(grey[:, :, None], 3, axis=2).astype(np.float32) * np.float32(0.97)
        cover = np.ones(grey.shape, np.float32)
    else:
        left, top = -side - 1, -end - 1
        width = round((case.screen_width_mm + 2 * side + 2) * s)
        height = round((case.screen_height_mm + 2 * end + 2) * s)
        image, cover = np.zeros((height, width, 3), np.float32), np.zeros((height, width), np.float32)
    body = np.zeros(cover.shape, np.uint8)
    x0, y0 = round((-side - left) * s), round((-end - top) * s)
    x1, y1 = round((case.screen_width_mm + side - left) * s), round((case.screen_height_mm + end - top) * s)
    r = round(BODY_CORNER_MM * s)
    cv2.rectangle(body, (x0 + r, y0), (x1 - r, y1), 255, -1)
    cv2.rectangle(body, (x0, y0 + r), (x1, y1 - r), 255, -1)
    for cx, cy in ((x0 + r, y0 + r), (x1 - r, y0 + r), (x1 - r, y1 - r), (x0 + r, y1 - r)):
        cv2.circle(body, (cx, cy), r, 255, -1, lineType=cv2.LINE_AA)
    body_alpha = body.astype(np.float32) / 255
    image = image * (1 - body_alpha[:, :, None]) + np.array(BODY_RGB, np.float32) * body_alpha[:, :, None]
    return image, np.maximum(cover, body_alpha), (left, top)


def _over(frame: np.ndarray, layer: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    return cv2.blendLinear(layer, frame, alpha, 1.0 - alpha)


def _downscale(homography: np.ndarray, point: np.ndarray) -> float:
    """How many source pixels fall on one frame pixel near `point` (source px)."""
    ring = point + np.array([[0, 0], [1, 0], [0, 1]], np.float64)
    mapped = cv2.perspectiveTransform(ring[None], homography)[0]
    (ax, ay), (bx, by) = mapped[1] - mapped[0], mapped[2] - mapped[0]
    area = abs(ax * by - ay * bx)
    return float(1 / np.sqrt(max(area, 1e-9)))


def _warp_layer(
    image: np.ndarray, alpha: np.ndarray, homography: np.ndarray, size: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray]:
    """A layer (pixel centres → frame by `homography`) and its coverage, blurred as much as the
    camera shrinks them so that they do not alias: a minified edge lands where it truly is."""
    height, width = alpha.shape
    sigma = 0.45 * _downscale(homography, np.array([width / 2, height / 2], np.float64))
    if sigma <= 0.5:
        return (
            cv2.warpPerspective(image, homography, size, flags=cv2.INTER_LINEAR),
            cv2.warpPerspective(alpha, homography, size, flags=cv2.INTER_LINEAR),
        )
    pad = int(np.ceil(3 * sigma)) + 1
    image = cv2.GaussianBlur(cv2.copyMakeBorder(image, pad, pad, pad, pad, cv2.BORDER_REPLICATE), (0, 0), sigma)
    alpha = cv2.GaussianBlur(cv2.copyMakeBorder(alpha, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0), (0, 0), sigma)
    shifted = homography @ np.array([[1, 0, -pad], [0, 1, -pad], [0, 0, 1]], np.float64)
    return (
        cv2.warpPerspective(image, shifted, size, flags=cv2.INTER_LINEAR),
        cv2.warpPerspective(alpha, shifted, size, flags=cv2.INTER_LINEAR),
    )


def _light(size: tuple[int, int], light: Lighting) -> np.ndarray:
    width, height = size
    ys, xs = np.mgrid[0:height, 0:width].astype(np.float32)
    angle = np.radians(light.falloff_deg)
    along = ((xs - width / 2) * np.cos(angle) + (ys - height / 2) * np.sin(angle)) / np.hypot(width, height) + 0.5
    vignette = 1 - 0.15 * (((xs - width / 2) / width) ** 2 + ((ys - height / 2) / height) ** 2)
    return light.exposure * (1 - light.falloff * along) * vignette


def render_frame(
    screenshot: np.ndarray,
    pose: CameraPose = CameraPose(),
    light: Lighting = Lighting(),
    case: PhoneCase | None = None,
    markers: bool = True,
    seed: int = 0,
) -> SyntheticFrame:
    """One camera frame of `screenshot` on the phone in `case` (default the standard one), seen
    from `pose` under `light`; `markers`: whether the holder plate with its markers is there."""
    case = case or PhoneCase()
    rng = np.random.default_rng(seed)
    size = pose.size
    table = pose.table_homography(case)
    frame = _table(size, rng)

    plate, cover, (left, top) = _plate(case, markers)
    plate_to_frame = table @ np.array(
        [
            [1 / SHEET_PX_PER_MM, 0, left + 0.5 / SHEET_PX_PER_MM],
            [0, 1 / SHEET_PX_PER_MM, top + 0.5 / SHEET_PX_PER_MM],
            [0, 0, 1],
        ]
    )
    frame = _over(frame, *_warp_layer(plate, cover, plate_to_frame, size))

    height_px, width_px = screenshot.shape[:2]
    pixels_to_mm = np.diag([case.screen_width_mm / width_px, case.screen_height_mm / height_px, 1.0])
    screen_homography = table @ pixels_to_mm
    centres = screen_homography @ np.array([[1, 0, 0.5], [0, 1, 0.5], [0, 0, 1]])
    glass = np.ones((height_px, width_px), np.float32)
    frame = _over(frame, *_warp_layer(screenshot.astype(np.float32), glass, centres, size))

    frame = cv2.multiply(frame, cv2.merge([_light(size, light)] * 3))
    if light.glare is not None:
        gx, gy, radius = light.glare
        ys, xs = np.mgrid[0 : size[1], 0 : size[0]].astype(np.float32)
        spot = np.exp(-(((xs - gx * size[0]) ** 2 + (ys - gy * size[1]) ** 2) / (2 * (radius * size[0]) ** 2)))
        frame = cv2.add(frame, cv2.merge([GLARE_PEAK * spot] * 3))
    if light.blur > 0:
        frame = cv2.GaussianBlur(frame, (0, 0), light.blur)
    if light.noise > 0:
        frame = cv2.add(frame, _gaussian_noise(frame.shape, light.noise, rng))
    corners_mm = np.array(
        [[0, 0], [case.screen_width_mm, 0], [case.screen_width_mm, case.screen_height_mm], [0, case.screen_height_mm]],
        np.float64,
    )
    corners = cv2.perspectiveTransform(corners_mm[None], table)[0]
    return SyntheticFrame(cv2.convertScaleAbs(frame), corners, screen_homography)
