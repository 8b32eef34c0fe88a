"""How well a rectifier turns camera frames back into the screenshot: corner error (the true screen
corners, mapped through the rectifier's homography, against the screenshot's corners, in screenshot
px), SSIM of the rectified screen against the true screenshot (grey, Gaussian window σ 1.5, as Wang
et al. 2004), and time per frame. `measure_synthetic` runs a rectifier over synthetic frames
(synthetic_camera) of several screens, poses and lights; benchmarks/rig.py reports it."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import cv2
import numpy as np

from ..errors import RectifyError
from ..screen import Frame
from .phone_case import PhoneCase
from .synthetic_camera import CameraPose, Lighting, render_frame

SSIM_SIGMA = 1.5


def ssim(image: np.ndarray, reference: np.ndarray) -> float:
    """Mean structural similarity of two same-size images (RGB or grey, uint8), on grey."""
    if image.shape[:2] != reference.shape[:2]:
        raise ValueError(f"SSIM needs images of one size, not {image.shape[:2]} and {reference.shape[:2]}")

    def grey(picture):
        picture = cv2.cvtColor(picture, cv2.COLOR_RGB2GRAY) if picture.ndim == 3 else picture
        return picture.astype(np.float32)

    x, y = grey(image), grey(reference)
    c1, c2 = (0.01 * 255) ** 2, (0.03 * 255) ** 2

    def blur(values):
        return cv2.GaussianBlur(values, (0, 0), SSIM_SIGMA)

    mx, my = blur(x), blur(y)
    vx, vy, cxy = blur(x * x) - mx * mx, blur(y * y) - my * my, blur(x * y) - mx * my
    index = ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2))
    return float(index.mean())


def corner_errors_px(homography: np.ndarray, true_corners: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """How far (screenshot px) the rectifier puts each true screen corner from where it belongs."""
    width, height = size
    target = np.array([[0, 0], [width, 0], [width, height], [0, height]], np.float64)
    mapped = cv2.perspectiveTransform(np.asarray(true_corners, np.float64)[None], homography)[0]
    return np.linalg.norm(mapped - target, axis=1)


# Camera stands over the phone's bottom edge (its top is the image's top), or beside it (its top
# to the image's right): near, far, tilted, turned; the lights from even to uneven, blurred, noisy.
SYNTHETIC_POSES = (
    CameraPose(distance_mm=380, tilt_deg=20),
    CameraPose(distance_mm=330, tilt_deg=35, yaw_deg=8, roll_deg=-3, shift_mm=(4, -6)),
    CameraPose(distance_mm=260, tilt_deg=30, yaw_deg=90, roll_deg=4),
    CameraPose(distance_mm=240, tilt_deg=15, yaw_deg=84, shift_mm=(-3, 5), focal_px=1300),
)
SYNTHETIC_LIGHTS = (
    Lighting(exposure=0.95, falloff=0.1, noise=1.5, blur=0.6),
    Lighting(exposure=0.9, falloff=0.35, falloff_deg=120, noise=2.5, blur=0.9),
    Lighting(exposure=0.8, falloff=0.25, falloff_deg=-40, noise=3.0, blur=1.3),
)
SYNTHETIC_SCREENS = (("news", "light"), ("news", "dark"), ("shop", "light"))


def top_of(pose: CameraPose) -> str:
    """The `contour` rectifier's rule for a synthetic pose: where the phone's top lands in the image."""
    turn = pose.yaw_deg % 360
    return {0: "image_top", 1: "image_right", 2: "image_bottom", 3: "image_left"}[int(((turn + 45) % 360) // 90)]


@dataclass
class RectifyScore:
    corner_errors_px: list[float] = field(default_factory=list)
    ssims: list[float] = field(default_factory=list)
    milliseconds: list[float] = field(default_factory=list)
    refusals: list[str] = field(default_factory=list)

    def summary(self) -> dict:
        def stat(values, q):
            return round(float(np.percentile(values, q)), 3) if values else None

        return {
            "rectify_corner_error_px_p95": stat(self.corner_errors_px, 95),
            "rectify_corner_error_px_p50": stat(self.corner_errors_px, 50),
            "rectify_ssim_p50": stat(self.ssims, 50),
            "rectify_ssim_min": stat(self.ssims, 0),
            "rectify_ms_p50": stat(self.milliseconds, 50),
            "rectify_frames": len(self.ssims) + len(self.refusals),
            "rectify_refused": len(self.refusals),
        }


def score_frames(rectifier, frames) -> RectifyScore:
    """`frames`: (SyntheticFrame, true screenshot) pairs; a rectifier with locate() and rectify()."""
    score = RectifyScore()
    for synthetic, screenshot in frames:
        start = time.perf_counter()
        try:
            image = rectifier.rectify(Frame(synthetic.image, source="synthetic"))
        except RectifyError as error:
            score.refusals.append(f"{error.reason}: {error}")
            continue
        score.milliseconds.append((time.perf_counter() - start) * 1000)
        quad = rectifier.locate(synthetic.image)
        score.corner_errors_px.extend(corner_errors_px(quad.homography, synthetic.screen_corners, quad.size).tolist())
        reference = (
            screenshot
            if screenshot.shape[:2] == image.shape[:2]
            else cv2.resize(screenshot, image.shape[1::-1], interpolation=cv2.INTER_AREA)
        )
        score.ssims.append(ssim(image, reference))
    return score


def synthetic_frames(
    poses=SYNTHETIC_POSES,
    lights=SYNTHETIC_LIGHTS,
    screens=SYNTHETIC_SCREENS,
    markers: bool = True,
    case: PhoneCase | None = None,
    seed: int = 0,
):
    """(pose, SyntheticFrame, screenshot) for every screen × pose × light, one after another."""
    from ..sim.runtime.phone import Phone

    case = case or PhoneCase()
    for s, (app, theme) in enumerate(screens):
        screenshot = Phone(app, theme=theme, size=(case.screen_width_px, case.screen_height_px), seed=seed).screenshot()
        for p, pose in enumerate(poses):
            for q, light in enumerate(lights):
                frame_seed = seed * 1000 + s * 100 + p * 10 + q
                yield pose, render_frame(screenshot, pose, light, case, markers=markers, seed=frame_seed), screenshot


def measure_synthetic(
    rectifier: str = "markers",
    poses=SYNTHETIC_POSES,
    lights=SYNTHETIC_LIGHTS,
    screens=SYNTHETIC_SCREENS,
    seed: int = 0,
    **params,
) -> dict:
    """Corner error, SSIM and time of the rectifier `markers` or `contour` (with `params`) over
    synthetic frames; frames of the contour rectifier have no markers and its `top` follows the pose."""
    from ..rectifiers.contour import ContourRectifier
    from ..rectifiers.markers import MarkersRectifier

    score = RectifyScore()
    for pose, synthetic, screenshot in synthetic_frames(
        poses, lights, screens, markers=rectifier == "markers", seed=seed
    ):
        if rectifier == "markers":
            instance = MarkersRectifier(**params)
        elif rectifier == "contour":
            instance = ContourRectifier(**{"top": top_of(pose), **params})
        else:
            raise ValueError(f"measure_synthetic knows the rectifiers markers and contour, not {rectifier!r}")
        one = score_frames(instance, [(synthetic, screenshot)])
        for name in ("corner_errors_px", "ssims", "milliseconds", "refusals"):
            getattr(score, name).extend(getattr(one, name))
    return {"rectifier": rectifier, **score.summary(), "refusals": score.refusals[:5]}
