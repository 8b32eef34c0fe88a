"""Calibration, the peripheral way, shared by simulated and real arms: the arm taps known points of its
own frame on a calibration screen that draws a dot where it is touched, the camera finds each dot in
the rectified screen, and a homography (OpenCV) maps screen pixels to arm coordinates on the glass.

The result is a JSON file (the homography, what it was made for, when, and its residual error in mm),
reused while the rig stays the same and refused, with the command that makes a new one, when it does not.
By default it lives in $PERIGURU_CALIBRATION_DIR, else ~/.cache/periguru/calibration, named by a hash
of the rig's configuration (camera pose, arm base, phone case).
"""

from __future__ import annotations

import datetime
import importlib
import json
import os
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import cv2
import numpy as np

from ..errors import PeriguruError

if TYPE_CHECKING:
    from omegaconf import DictConfig

CALIBRATION_DIR_VARIABLE = "PERIGURU_CALIBRATION_DIR"
HOW_TO_CALIBRATE = "periguru calibrate +rig=mujoco"
DOT_MIN_AREA_PX = 40  # in the rectified screenshot: a dot of a few mm is hundreds of pixels
DOT_LEVEL = 50  # grey levels a dot is darker than the screen around it


class CalibrationError(PeriguruError):
    """No usable calibration: missing, made for another rig, or a calibration run that failed."""


def calibration_dir() -> Path:
    return Path(os.environ.get(CALIBRATION_DIR_VARIABLE) or Path.home() / ".cache" / "periguru" / "calibration")


def calibration_path(rig_id: str, directory: str | Path | None = None, path: str | Path | None = None) -> Path:
    if path:
        return Path(path).expanduser()
    return (Path(directory).expanduser() if directory else calibration_dir()) / f"{rig_id}.json"


@dataclass
class Calibration:
    """`homography` maps screenshot pixels (u, v, 1) of a `screen_size` screen to arm-frame (x, y, w)
    metres on the glass; `rig_id` names the configuration it was made for."""

    homography: list[list[float]]
    screen_size: list[int]
    rig_id: str
    camera_pose: dict = field(default_factory=dict)
    nominal_base: list[float] = field(default_factory=list)
    made_at: str = ""
    residual_mm: float = 0.0  # root mean square over the calibration points
    max_residual_mm: float = 0.0
    points: list[dict] = field(default_factory=list)  # {"screen": [u, v], "arm": [x, y]}

    def to_arm(
        self, u: float, v: float, width: float | None = None, height: float | None = None
    ) -> tuple[float, float]:
        """A point of a screen of `width` x `height` pixels (default the calibrated size), in the arm's frame."""
        sx = self.screen_size[0] / width if width else 1.0
        sy = self.screen_size[1] / height if height else 1.0
        x, y, w = np.asarray(self.homography) @ np.array([u * sx, v * sy, 1.0])
        return float(x / w), float(y / w)

    def save(self, path: Path) -> Path:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(asdict(self), indent=1))
        tmp.replace(path)
        return path

    @classmethod
    def load(cls, path: Path) -> Calibration:
        try:
            data = json.loads(Path(path).read_text())
            return cls(**data)
        except (OSError, ValueError, TypeError) as exc:
            raise CalibrationError(
                f"the calibration file {path} cannot be read ({exc}): make a new one with `{HOW_TO_CALIBRATE}`"
            ) from None


def require_calibration(path: Path, rig_id: str, how: str = HOW_TO_CALIBRATE) -> Calibration:
    """The calibration at `path` if it was made for this rig; else a CalibrationError saying how to make one."""
    if not Path(path).exists():
        raise CalibrationError(
            f"the rig has no calibration (looked for {path}): make one with `{how}` "
            f"(it taps a grid of points on a calibration screen and takes about a minute)"
        )
    calibration = Calibration.load(path)
    if calibration.rig_id != rig_id:
        raise CalibrationError(
            f"the calibration {path} is stale: it was made on {calibration.made_at or 'an unknown date'} "
            f"for another rig (id {calibration.rig_id}; this rig is {rig_id}: the camera pose, the "
            f"arm's base or the phone case changed). Make a new one with `{how}`"
        )
    return calibration


def fit_homography(screen_points, arm_points, model: str = "homography") -> tuple[np.ndarray, np.ndarray]:
    """The least-squares map from screen pixels to arm metres, as a 3x3 homography, and each point's residual
    in mm. `model` "affine" fits 6 parameters instead of 8: exact for a flat screen under an arm whose
    plane is the glass's, and far steadier beyond the tapped grid (no perspective terms fitted to noise)."""
    src = np.asarray(screen_points, np.float64).reshape(-1, 2)
    dst = np.asarray(arm_points, np.float64).reshape(-1, 2)
    if model not in ("homography", "affine"):
        raise CalibrationError(f"the calibration's model is 'homography' or 'affine', not {model!r}")
    if len(src) < 4:
        raise CalibrationError(f"a homography needs at least 4 calibration points, not {len(src)}")
    homography: np.ndarray | None
    if model == "affine":
        design = np.c_[src, np.ones(len(src))]
        affine, _, rank, _ = np.linalg.lstsq(design, dst, rcond=None)
        homography = np.vstack([affine.T, [0.0, 0.0, 1.0]]) if rank == 3 else None
    else:
        homography, _ = cv2.findHomography(src, dst, 0)
    if homography is None:
        raise CalibrationError(
            "the calibration points fit no homography (all on one line?): tap a grid that spans the screen"
        )
    mapped = cv2.perspectiveTransform(src.reshape(-1, 1, 2), homography).reshape(-1, 2)
    return homography, np.linalg.norm(mapped - dst, axis=1) * 1000.0


def new_calibration(
    screen_points,
    arm_points,
    screen_size,
    rig_id: str,
    camera_pose: dict | None = None,
    nominal_base=None,
    model: str = "homography",
) -> Calibration:
    homography, residuals = fit_homography(screen_points, arm_points, model)
    return Calibration(
        homography=homography.tolist(),
        screen_size=[int(v) for v in screen_size],
        rig_id=rig_id,
        camera_pose=dict(camera_pose or {}),
        nominal_base=list(nominal_base or []),
        made_at=datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        residual_mm=float(np.sqrt(np.mean(residuals**2))),
        max_residual_mm=float(residuals.max()),
        points=[
            {"screen": [float(u), float(v)], "arm": [float(x), float(y)]}
            for (u, v), (x, y) in zip(np.asarray(screen_points), np.asarray(arm_points))
        ],
    )


def _small_grey(screen: np.ndarray, shrink: int) -> np.ndarray:
    grey = cv2.cvtColor(screen, cv2.COLOR_RGB2GRAY) if screen.ndim == 3 else screen
    return cv2.resize(
        grey, (max(1, grey.shape[1] // shrink), max(1, grey.shape[0] // shrink)), interpolation=cv2.INTER_AREA
    )


def _blobs(darker: np.ndarray, shrink: int, least_px: float) -> list[tuple[float, float]]:
    """Centres (screen px) of the round blobs where `darker` (at 1/`shrink` size) is >= DOT_LEVEL,
    weighted by how much darker, away from the screen's edges (the rectified border may show a sliver
    of the bezel)."""
    mask = (darker >= DOT_LEVEL).astype(np.uint8)
    border = max(2, round(0.02 * darker.shape[1]))
    mask[:border, :], mask[-border:, :], mask[:, :border], mask[:, -border:] = 0, 0, 0, 0
    count, _, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    dots = []
    for i in range(1, count):
        x0, y0, w, h, area = (
            int(stats[i, k])
            for k in (cv2.CC_STAT_LEFT, cv2.CC_STAT_TOP, cv2.CC_STAT_WIDTH, cv2.CC_STAT_HEIGHT, cv2.CC_STAT_AREA)
        )
        if area * shrink * shrink < least_px or max(w, h) > 3 * min(w, h):
            continue  # specks, and lines rather than dots
        weight = darker[y0 : y0 + h, x0 : x0 + w].astype(np.float64)
        ys, xs = np.mgrid[y0 : y0 + h, x0 : x0 + w]
        total = weight.sum()
        u, v = (xs * weight).sum() / total, (ys * weight).sum() / total
        dots.append(((u + 0.5) * shrink - 0.5, (v + 0.5) * shrink - 0.5))
    return dots


def find_dots(screen: np.ndarray, shrink: int = 4) -> list[tuple[float, float]]:
    """The dark round dots on a light calibration screen (a rectified camera view), as (u, v) screen
    pixels: blobs darker than their surroundings by DOT_LEVEL, found at 1/`shrink` size."""
    small = _small_grey(screen, shrink)
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (31, 31))
    background = cv2.morphologyEx(small, cv2.MORPH_CLOSE, kernel)  # the screen with its dots filled in
    return _blobs(cv2.subtract(background, small), shrink, DOT_MIN_AREA_PX)


def find_new_dot(
    before: np.ndarray, after: np.ndarray, separation: float = 30.0, shrink: int = 4
) -> tuple[float, float] | None:
    """The dot that is in `after` and not in `before` (no dot of `before` within `separation` px):
    robust to the few pixels two rectified frames differ by. A dot that landed next to an old one
    merges with it into one blob; then the new dot is what darkened between the two frames. None when
    there is not exactly one."""
    if before.shape != after.shape:
        raise CalibrationError(f"two rectified screens of different sizes ({before.shape} and {after.shape})")
    old = find_dots(before, shrink)
    new = [d for d in find_dots(after, shrink) if all(np.hypot(d[0] - o[0], d[1] - o[1]) > separation for o in old)]
    if len(new) == 1:
        return new[0]
    darkened = cv2.subtract(_small_grey(before, shrink), _small_grey(after, shrink))
    new = _blobs(darkened, shrink, DOT_MIN_AREA_PX)
    return new[0] if len(new) == 1 else None


def calibrate_command(cfg: DictConfig) -> None:
    """`periguru calibrate +rig=NAME`: runs the rig's own calibrator (`rig.calibrator`, "module:function",
    called with the whole config), which makes and saves the calibration file."""
    rig = cfg.get("rig") or {}
    target = rig.get("calibrator")
    try:
        if not target:
            raise CalibrationError("no rig to calibrate: name one, e.g. `periguru calibrate +rig=mujoco`")
        module, _, function = str(target).partition(":")
        try:
            calibrator = getattr(importlib.import_module(module), function)
        except (ImportError, AttributeError) as exc:
            raise CalibrationError(
                f"the rig's calibrator {target} cannot be loaded ({exc}); is its plugin installed?"
            ) from None
        calibrator(cfg)
    except PeriguruError as error:
        print(f"periguru calibrate: error: {error}", file=sys.stderr)
        sys.exit(2)
