"""The soft keyboard's keys as the camera sees them: the standard layout (periguru.sim.runtime.keyboard,
the same rows any Android-like keyboard draws) scaled into the perceived Keyboard element's box. The box
spans the four key rows; the layout puts them 8 dp under the keyboard's top and 56 dp apart."""

from __future__ import annotations

from periguru.geometry import Box
from periguru.sim.runtime.keyboard import ROW_DP, TOP_PAD_DP, keyboard_keys

ROWS = 4


def perceived_keys(box: Box, screen_width: float, page: str = "letters", shift: bool = False) -> dict[str, Box]:
    """Key code -> its box on the screen, for a keyboard whose key rows fill `box` (vertically)."""
    dp = box.height / (ROWS * ROW_DP)
    top = box.y0 - TOP_PAD_DP * dp
    keys = keyboard_keys(screen_width, top, dp, page, shift)
    return {key.code: key.box for key in keys}
