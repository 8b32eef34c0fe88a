"""What the camera's sensor and lens do to the rendered image: exposure, a glare spot, blur, noise."""

from __future__ import annotations

import cv2
import numpy as np

from .settings import CameraSettings, LightSettings


def glare_mask(height: int, width: int, light: LightSettings) -> np.ndarray | None:
    if light.glare_strength <= 0 or light.glare_radius <= 0:
        return None
    cx, cy = light.glare_at[0] * width, light.glare_at[1] * height
    sigma = light.glare_radius * height
    ys, xs = np.mgrid[0:height, 0:width].astype(np.float32)
    blob = np.exp(-((xs - cx) ** 2 + (ys - cy) ** 2) / (2 * sigma * sigma))
    return (light.glare_strength * blob)[:, :, None]


class Sensor:
    """Applies the camera's imperfections, the same glare every frame and fresh noise each (OpenCV's
    saturating arithmetic on 8 bits: a 1920x1080 frame takes a few tens of milliseconds)."""

    def __init__(self, camera: CameraSettings, light: LightSettings, seed: int = 0):
        self.camera = camera
        mask = glare_mask(camera.height, camera.width, light)
        self.keep = self.veil = None
        self.window = (slice(0, 0), slice(0, 0))
        if mask is not None and mask.max() * 255 >= 0.5:
            ys, xs = np.nonzero(mask[:, :, 0] * 255 >= 0.5)  # only where the glare adds a grey level
            self.window = (slice(ys.min(), ys.max() + 1), slice(xs.min(), xs.max() + 1))
            part = mask[self.window]
            # a veiling highlight brightens towards white: out = in * (1 - g) + 255 * g
            self.keep = np.repeat(1.0 - part, 3, axis=2).astype(np.float32)
            self.veil = np.repeat(255.0 * part, 3, axis=2).astype(np.float32)
        cv2.setRNGSeed(int(seed) & 0x7FFFFFFF)
        self.noise = np.empty((camera.height, camera.width, 3), np.int16)

    def develop(self, rendered: np.ndarray) -> np.ndarray:
        return self.expose(self.focus(rendered))

    def focus(self, rendered: np.ndarray) -> np.ndarray:
        """What reaches the sensor: exposure, the glare's veil and the lens's blur (the same each frame)."""
        c = self.camera
        image = rendered
        if c.exposure_ev:
            image = cv2.convertScaleAbs(image, alpha=2.0**c.exposure_ev)
        if self.keep is not None and image.shape[:2] == (c.height, c.width):
            image = image.copy() if image is rendered else image
            lit = cv2.add(cv2.multiply(image[self.window].astype(np.float32), self.keep), self.veil)
            image[self.window] = cv2.convertScaleAbs(lit)
        if c.blur > 0:
            image = cv2.GaussianBlur(image, (0, 0), c.blur)
        return image

    def expose(self, focused: np.ndarray) -> np.ndarray:
        """One exposure: fresh sensor noise on every channel, saturated to 8 bits."""
        c = self.camera
        image = focused
        if c.noise > 0 and image.shape == self.noise.shape:
            # per channel: a scalar mean and deviation would give cv2.randn noise in the first channel only
            cv2.randn(self.noise, (0.0,) * 3, (c.noise,) * 3)
            image = cv2.add(image, self.noise, dtype=cv2.CV_8U)
        return np.ascontiguousarray(image)

    def develop_burst(self, rendered: np.ndarray, frames: int) -> np.ndarray:
        """The mean of `frames` exposures of one still scene, each with its own noise: a burst
        averaged cuts the sensor's noise by the square root of `frames` (blur and light stay)."""
        if frames < 1:
            raise ValueError(f"a burst has at least 1 frame, not {frames}")
        focused = self.focus(rendered)
        if frames == 1:
            return self.expose(focused)
        total = np.zeros(focused.shape, np.float32)
        for _ in range(frames):
            total += self.expose(focused)
        return np.ascontiguousarray(np.round(total / frames).astype(np.uint8))
