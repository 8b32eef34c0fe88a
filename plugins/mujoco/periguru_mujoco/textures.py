"""The two textures of the scene: the holder plate's print (white, the four ArUco markers exactly where
`PhoneCase` puts them) and the phone's screen (the simulated phone's pixels, re-uploaded when it redraws).

A 2D texture on a plane geom is stretched over the plane once, its first row at the plane's +y edge
and its first column at the -x edge, which is the screen's own orientation in this scene."""

from __future__ import annotations

import cv2
import mujoco
import numpy as np

from periguru.rig.phone_case import PhoneCase

PLATE_MARGIN_MM = 30.0  # the plate reaches this far beyond the screen's edges
PLATE_PX_PER_MM = 8.0


def plate_size_mm(case: PhoneCase) -> tuple[float, float]:
    return case.screen_width_mm + 2 * PLATE_MARGIN_MM, case.screen_height_mm + 2 * PLATE_MARGIN_MM


def plate_image(case: PhoneCase, px_per_mm: float = PLATE_PX_PER_MM) -> np.ndarray:
    """The plate's print, RGB: off-white with each marker drawn by cv2.aruco.generateImageMarker at its
    place (centre from PhoneCase, in mm from the screen's top-left corner)."""
    width_mm, height_mm = plate_size_mm(case)
    image = np.full((round(height_mm * px_per_mm), round(width_mm * px_per_mm), 3), 235, np.uint8)
    dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, case.dictionary))
    side = round(case.marker_side_mm * px_per_mm)
    for marker in case.markers:
        glyph = cv2.aruco.generateImageMarker(dictionary, marker.id, side)
        left = round((marker.x_mm + PLATE_MARGIN_MM - case.marker_side_mm / 2) * px_per_mm)
        top = round((marker.y_mm + PLATE_MARGIN_MM - case.marker_side_mm / 2) * px_per_mm)
        white = round(case.marker_side_mm * px_per_mm / 6)  # a quiet zone as wide as one marker cell
        image[top - white : top + side + white, left - white : left + side + white] = 255
        image[top : top + side, left : left + side] = glyph[:, :, None]
    return image


class TextureSlot:
    """One texture of a compiled model, written into `model.tex_data` and uploaded to a renderer."""

    def __init__(self, model: mujoco.MjModel, name: str):
        self.model = model
        self.id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TEXTURE, name)
        if self.id < 0:
            raise KeyError(f"the scene has no texture {name!r}")
        self.height = int(model.tex_height[self.id])
        self.width = int(model.tex_width[self.id])
        self.channels = int(model.tex_nchannel[self.id])
        self.address = int(model.tex_adr[self.id])

    def write(self, image: np.ndarray) -> None:
        if image.shape[:2] != (self.height, self.width):
            image = cv2.resize(image, (self.width, self.height), interpolation=cv2.INTER_AREA)
        if self.channels == 4:
            image = np.concatenate([image, np.full(image.shape[:2] + (1,), 255, np.uint8)], axis=2)
        size = self.height * self.width * self.channels
        self.model.tex_data[self.address : self.address + size] = np.ascontiguousarray(
            image[:, :, : self.channels]
        ).reshape(-1)

    def upload(self, renderer: mujoco.Renderer) -> None:
        renderer._gl_context.make_current()
        mujoco.mjr_uploadTexture(self.model, renderer._mjr_context, self.id)
