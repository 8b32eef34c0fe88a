"""The size of the screenshot a rectifier warps to: given, or the phone case's."""

from __future__ import annotations

from ..rig.phone_case import PhoneCase


def output_size(width: int, height: int, case: PhoneCase) -> tuple[int, int]:
    if (width > 0) != (height > 0):
        raise ValueError(f"give both width and height of the rectified screen, or neither (got {width}x{height})")
    if width <= 0:
        return case.screen_width_px, case.screen_height_px
    if width < 16 or height < 16:
        raise ValueError(f"a rectified screen of {width}x{height} px is too small to read")
    return int(width), int(height)
