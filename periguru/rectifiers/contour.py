"""Rectifier `contour`: no markers; the screen is found as the lit quadrilateral inside the phone's
dark bezel (bright regions over a ladder of thresholds, outlines reduced to four corners), its edges
refined to sub-pixel lines, its proportions checked against the expected screen's, its top chosen by
the `top` rule (screen_orientation), then warped. Frames with no such screen, a screen cut by the
frame's edge, too dark, glared or implausible are refused with a RectifyError that says why."""

from __future__ import annotations

import cv2
import numpy as np

from .. import hookimpl
from ..errors import RectifyError
from ..perception.image_checks import checked_image
from ..rig.phone_case import PhoneCase
from ..screen import Frame
from .bezel_bleed import BLEED_CAMERA_PX, check_bleed, without_bezel_bleed
from .bright_quads import find_bright_quads
from .denoise import check_denoise, warp_denoised
from .edge_refine import MIN_EDGE_SEEN, refine_quad
from .frame_quality import check_frame_lit, check_screen_readable, dim_error, largest_saturated_share, luminance
from .light_correction import check_light_correction, correct_light
from .output_size import output_size
from .rectangle_aspect import rectangle_aspect
from .screen_orientation import check_top_rule, orient
from .screen_quad import ScreenQuad, check_quad

SIDE_NAMES = ("top", "right", "bottom", "left")
OUTWARD_SHARE = 0.07  # the true edge may lie this share of the long side beyond the rough one (dark content)
WORK_PX = 960
FRAME_GLARE_SHARE = 0.002  # of the frame: a glare patch this large can hide a screen's edge
SEARCH_SHARE = 0.7  # screens down to this share of min_screen_px are found (then refused as too small)


def _short_over_long(ratio: float) -> float:
    return min(ratio, 1 / ratio) if ratio > 0 else 0.0


class ContourRectifier:
    """`width`×`height`: the rectified screen (0: the phone case's 1080×2340), whose proportions the
    found screen must match within `aspect_tolerance` (a share); `top`: which end is the phone's top
    (image_top, image_bottom, image_left, image_right); `focal_px`: the camera's focal length if
    known (0: estimated from the perspective); `light`: the clean-up of light_correction
    (gain, the default; none, flat_field, unsharp, all);
    `max_glare`: the largest saturated patch tolerated, as a share of the screen; `min_screen_px`:
    the screen's shortest side in the frame; `denoise`: the camera's noise removed before the warp
    (periguru.rectifiers.denoise: bilateral, the default; nl_means; none); `bezel_bleed`: how far (camera
    px) the bezel's blur reaches into the screen's border, replaced by the screen's own pixels
    (periguru.rectifiers.bezel_bleed; 0 keeps it)."""

    def __init__(
        self,
        width: int = 0,
        height: int = 0,
        top: str = "image_top",
        aspect_tolerance: float = 0.2,
        focal_px: float = 0.0,
        light: str = "gain",
        max_glare: float = 0.01,
        min_screen_px: float = 120.0,
        denoise: str = "bilateral",
        bezel_bleed: float = BLEED_CAMERA_PX,
    ):
        self.size = output_size(width, height, PhoneCase())
        self.denoise, self.bezel_bleed = check_denoise(denoise), check_bleed(bezel_bleed)
        self.top, self.light = check_top_rule(top), check_light_correction(light)
        if not 0 < aspect_tolerance < 1:
            raise ValueError(f"aspect_tolerance is a share between 0 and 1, not {aspect_tolerance}")
        self.aspect_tolerance, self.focal_px = aspect_tolerance, focal_px
        self.max_glare, self.min_screen_px = max_glare, min_screen_px
        self.expected = _short_over_long(self.size[0] / self.size[1])

    def rectify(self, frame: Frame) -> np.ndarray:
        image = checked_image(frame.image)
        quad = self.locate(image)
        screen = without_bezel_bleed(warp_denoised(image, quad, self.denoise), quad, self.bezel_bleed)
        check_screen_readable(screen, self.max_glare)
        return correct_light(screen, self.light)

    def aspect_error(self, corners: np.ndarray, frame_size: tuple[int, int]) -> float:
        found = _short_over_long(rectangle_aspect(corners, frame_size, self.focal_px))
        return abs(found / self.expected - 1)

    def locate(self, image: np.ndarray) -> ScreenQuad:
        """The screen's corners in the frame; a RectifyError where no plausible screen is found."""
        check_frame_lit(image)
        gray = luminance(image)
        frame_size = (gray.shape[1], gray.shape[0])
        scale = min(1.0, WORK_PX / max(gray.shape))
        small = cv2.resize(
            gray, (round(gray.shape[1] * scale), round(gray.shape[0] * scale)), interpolation=cv2.INTER_AREA
        )
        small = cv2.GaussianBlur(small, (0, 0), 1.0)
        min_area = (SEARCH_SHARE * self.min_screen_px * scale) ** 2 / self.expected
        search = find_bright_quads(small, min_area)
        fitting, misfits = [], []
        for quad in search.quads:
            corners = (quad.corners + 0.5) / scale - 0.5
            error = self.aspect_error(corners, frame_size)
            (fitting if error <= self.aspect_tolerance else misfits).append((quad, corners, error))
        if not fitting:
            raise self._nothing_found(search, misfits, frame_size, image)
        _, corners, _ = max(fitting, key=lambda item: item[0].area)
        inward = 3.0 / scale + 4.0
        outward = max(
            inward, OUTWARD_SHARE * float(np.linalg.norm(corners - np.roll(corners, -1, axis=0), axis=1).max())
        )
        corners, seen = refine_quad(gray.astype(np.float32), corners, inward, outward)
        corners, seen = orient(corners, self.top, seen)
        if seen.min() < MIN_EDGE_SEEN:
            sides = " and ".join(side for side, share in zip(SIDE_NAMES, seen) if share < MIN_EDGE_SEEN)
            raise RectifyError(
                f"the screen's {sides} edge is seen along only {100 * seen.min():.0f}% of its length "
                f"(dark content against the dark bezel, or glare): the screen would come out "
                f"cropped; brighten the screen or use a light theme, or put the phone in the "
                f"marker case (rectifier=markers)",
                "faint_edge",
                retry=True,
            )
        quad = ScreenQuad(corners, self.size)
        check_quad(quad, frame_size, self.min_screen_px, "screen outline")
        error = self.aspect_error(corners, frame_size)
        if error > self.aspect_tolerance:
            raise RectifyError(
                f"the screen outline's proportions are {100 * error:.0f}% off the expected "
                f"{self.size[0]}x{self.size[1]} after refining its edges: an implausible fit; "
                f"check that the whole screen is in view and lit",
                "implausible",
                retry=True,
            )
        return quad

    def _nothing_found(self, search, misfits, frame_size, image) -> RectifyError:
        width, height = frame_size
        glare = largest_saturated_share(image)
        if glare > FRAME_GLARE_SHARE:
            return RectifyError(
                f"no screen outline found, and a saturated patch covers {100 * glare:.1f}% of the "
                f"frame: glare or overexposure hides the screen's edges; move the light, tilt the "
                f"camera, or lower its exposure",
                "glare",
                retry=True,
            )
        if search.cut_by_border > max((q.area for q, _, _ in misfits), default=0.0):
            return RectifyError(
                f"the screen runs off the edge of the {width}x{height} frame: only part of the "
                f"phone is in view; move the camera or the phone so that the whole screen shows",
                "partial",
            )
        if misfits:
            quad, corners, error = max(misfits, key=lambda item: item[0].area)
            found = _short_over_long(rectangle_aspect(corners, frame_size, self.focal_px))
            return RectifyError(
                f"the brightest quadrilateral in view has proportions {found:.2f} (short/long), "
                f"not the screen's {self.expected:.2f} ({self.size[0]}x{self.size[1]}): it is not "
                f"the phone's screen, or the phone is partly covered; show the whole screen, or "
                f"set the rectifier's width and height to your phone's",
                "implausible",
            )
        return dim_error(image, "the screen's outline") or RectifyError(
            f"no phone screen in view: nothing in the {width}x{height} frame looks like a lit "
            f"screen inside a dark bezel (at least {self.min_screen_px:.0f} px across); put the "
            f"phone, screen on and up, under the camera",
            "no_phone",
        )


@hookimpl
def register_rectifiers(register):
    register("contour", ContourRectifier)
