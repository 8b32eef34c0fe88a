"""Synthetic camera frames shared by the rig-vision tests (rendered once per process)."""

from __future__ import annotations

from functools import lru_cache

from periguru.rig.synthetic_camera import CameraPose, Lighting, render_frame
from periguru.sim.runtime.phone import Phone

# A camera over the phone's bottom edge (its top at the image's top); one beside it, near (its top at
# the image's right, the long side along the image's width: the most pixels on the screen); one turned.
OVER = CameraPose(distance_mm=300, tilt_deg=25)
BESIDE = CameraPose(distance_mm=205, tilt_deg=28, yaw_deg=90, roll_deg=3)
TURNED = CameraPose(distance_mm=215, tilt_deg=20, yaw_deg=75, roll_deg=-4, shift_mm=(3, -4))
EVEN = Lighting()
UNEVEN = Lighting(exposure=0.9, falloff=0.35, falloff_deg=120, noise=2.5, blur=0.9)


@lru_cache(maxsize=8)
def screenshot(app: str = "news", theme: str = "light"):
    image = Phone(app, theme=theme).screenshot()
    image.flags.writeable = False
    return image


@lru_cache(maxsize=32)
def frame(
    pose: CameraPose = OVER,
    light: Lighting = EVEN,
    markers: bool = True,
    app: str = "news",
    theme: str = "light",
    seed: int = 0,
):
    return render_frame(screenshot(app, theme), pose, light, markers=markers, seed=seed)
