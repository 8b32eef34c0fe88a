"""Rectifier `markers`: the four ArUco markers on the phone case (periguru.rig.phone_case) give the
screen's homography; a frame missing markers, too dark, glared or with an implausible fit is refused
with a RectifyError that says why."""

from __future__ import annotations

import cv2
import numpy as np

from .. import hookimpl
from ..errors import RectifyError
from ..perception.image_checks import checked_image
from ..rig.phone_case import PhoneCase
from ..screen import Frame
from .bezel_bleed import BLEED_CAMERA_PX, check_bleed, without_bezel_bleed
from .denoise import check_denoise, warp_denoised
from .edge_refine import MIN_EDGE_SEEN, refine_quad
from .frame_quality import check_frame_lit, check_screen_readable, dim_error, luminance
from .light_correction import check_light_correction, correct_light
from .output_size import output_size
from .screen_quad import CORNER_NAMES, ScreenQuad, check_quad

EDGE_REACH_PX = 3.0  # frame px: how far the screen's edges may lie from where the markers put them
RANSAC_PX = 8.0  # a marker corner farther than this from the fit (in screenshot px) is an outlier


def _detector(case: PhoneCase):
    parameters = cv2.aruco.DetectorParameters()
    parameters.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
    parameters.cornerRefinementWinSize = 4
    parameters.cornerRefinementMinAccuracy = 0.01
    return cv2.aruco.ArucoDetector(case.aruco_dictionary(), parameters)


class MarkersRectifier:
    """`width`×`height`: the rectified screen (0: the phone case's 1080×2340); `min_markers`: how many
    of the four must be seen (3 by default: two markers fit the screen poorly); `light`: the clean-up
    of light_correction (gain, the default; none, flat_field, unsharp, all); `max_glare`: the largest
    saturated patch tolerated, as a share of the screen; `min_screen_px`: the screen's shortest side
    in the frame; `max_error_px`: the largest mean distance of the marker corners from the fit, in
    screenshot px; `refine_edges`: move the corners onto the screen's edges where all four are clearly
    seen (sub-pixel, within EDGE_REACH_PX of the markers' fit); `denoise`: the camera's noise removed
    before the warp (periguru.rectifiers.denoise: bilateral, the default; nl_means; none); `bezel_bleed`:
    how far (camera px) the bezel's blur reaches into the screen's border, replaced by the screen's own
    pixels (periguru.rectifiers.bezel_bleed; 0 keeps it); `case`: the phone case (a PhoneCase or its
    fields; default the standard one)."""

    def __init__(
        self,
        width: int = 0,
        height: int = 0,
        min_markers: int = 3,
        light: str = "gain",
        max_glare: float = 0.01,
        min_screen_px: float = 120.0,
        max_error_px: float = 6.0,
        refine_edges: bool = True,
        denoise: str = "bilateral",
        bezel_bleed: float = BLEED_CAMERA_PX,
        case: PhoneCase | dict | None = None,
    ):
        self.case = PhoneCase(**case) if isinstance(case, dict) else case or PhoneCase()
        self.size = output_size(width, height, self.case)
        if not 2 <= min_markers <= len(self.case.markers):
            raise ValueError(f"min_markers must be between 2 and {len(self.case.markers)}, not {min_markers}")
        self.min_markers, self.light = min_markers, check_light_correction(light)
        self.max_glare, self.min_screen_px, self.max_error_px = max_glare, min_screen_px, max_error_px
        self.refine_edges, self.denoise = refine_edges, check_denoise(denoise)
        self.bezel_bleed = check_bleed(bezel_bleed)
        self._detector = _detector(self.case)
        sx = self.size[0] / self.case.screen_width_mm
        sy = self.size[1] / self.case.screen_height_mm
        self._corners_px = {m.id: np.array(self.case.marker_corners_mm(m)) * (sx, sy) for m in self.case.markers}
        self._where = dict(zip(self.case.marker_ids, CORNER_NAMES))

    def rectify(self, frame: Frame) -> np.ndarray:
        image = checked_image(frame.image)
        quad = self.locate(image)
        screen = without_bezel_bleed(warp_denoised(image, quad, self.denoise), quad, self.bezel_bleed)
        check_screen_readable(screen, self.max_glare)
        return correct_light(screen, self.light)

    def locate(self, image: np.ndarray) -> ScreenQuad:
        """The screen's corners in the frame, from the markers; a RectifyError where they do not give one."""
        check_frame_lit(image)
        corners, ids, _ = self._detector.detectMarkers(luminance(image))
        found = {}
        for marker_corners, marker_id in zip(corners, [] if ids is None else ids.ravel()):
            if int(marker_id) in self._corners_px:
                found.setdefault(int(marker_id), []).append(marker_corners.reshape(4, 2).astype(np.float64))
        self._require_markers(found, image)
        frame_points = np.concatenate([c for marker_id in sorted(found) for c in found[marker_id]])
        screen_points = np.concatenate(
            [self._corners_px[marker_id] for marker_id in sorted(found) for _ in found[marker_id]]
        )
        homography, inliers = cv2.findHomography(frame_points, screen_points, cv2.RANSAC, RANSAC_PX)
        if homography is None:
            raise RectifyError(
                "the markers' corners fit no perspective (a degenerate view); look at the phone case less obliquely",
                "implausible",
                retry=True,
            )
        inliers = inliers.ravel().astype(bool)
        marker_of_point = np.concatenate([[marker_id] * 4 for marker_id in sorted(found) for _ in found[marker_id]])
        fitted = {int(m) for m in marker_of_point[inliers]}
        if len(fitted) < self.min_markers:
            raise RectifyError(
                f"the markers do not agree on where the screen is (only {len(fitted)} of "
                f"{len(found)} fit one perspective): a marker may be misprinted, bent or "
                f"reflecting; check the phone case",
                "implausible",
                retry=True,
            )
        projected = cv2.perspectiveTransform(frame_points[inliers][None], homography)[0]
        error = float(np.mean(np.linalg.norm(projected - screen_points[inliers], axis=1)))
        if error > self.max_error_px:
            raise RectifyError(
                f"the markers fit the screen's perspective only to {error:.1f} px (at most "
                f"{self.max_error_px:.1f}): the case may be bent or the lens distorts; "
                f"flatten the case or calibrate the lens",
                "implausible",
                retry=True,
            )
        screen_corners = cv2.perspectiveTransform(
            ScreenQuad(np.zeros((4, 2)), self.size).target[None], np.linalg.inv(homography)
        )[0]
        if self.refine_edges:
            screen_corners = self._onto_edges(luminance(image), screen_corners)
        quad = ScreenQuad(screen_corners, self.size)
        check_quad(quad, (image.shape[1], image.shape[0]), self.min_screen_px, "markers")
        return quad

    def _onto_edges(self, gray: np.ndarray, corners: np.ndarray) -> np.ndarray:
        """The markers' corners moved onto the screen's own edges where those are clearly seen (a lit
        screen in its dark bezel); a side not seen along most of its length keeps the markers' line."""
        refined, seen = refine_quad(gray.astype(np.float32), corners, EDGE_REACH_PX, EDGE_REACH_PX)
        if seen.min() < MIN_EDGE_SEEN or np.abs(refined - corners).max() > EDGE_REACH_PX:
            return corners
        return refined

    def _require_markers(self, found: dict, image: np.ndarray) -> None:
        if len(found) >= self.min_markers:
            return
        missing = [f"{i} ({self._where[i]})" for i in self.case.marker_ids if i not in found]
        if not found:
            raise dim_error(image, "the markers") or RectifyError(
                f"no phone case in view: none of the ArUco markers {list(self.case.marker_ids)} "
                f"({self.case.dictionary}) is in the {image.shape[1]}x{image.shape[0]} frame; "
                f"put the phone in its case under the camera, or use rectifier=contour for a "
                f"phone without markers",
                "no_phone",
            )
        raise RectifyError(
            f"only part of the phone case is in view: markers {sorted(found)} seen, "
            f"{', '.join(missing)} missing (at least {self.min_markers} of "
            f"{len(self.case.markers)} are needed); move the camera or the phone so that all "
            f"four corners show, and keep the arm and hands off the markers",
            "partial",
            retry=True,
        )


@hookimpl
def register_rectifiers(register):
    register("markers", MarkersRectifier)
