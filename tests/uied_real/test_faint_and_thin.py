"""What a real screen draws that is no control: a background's faint watermark and a slider's thin
upright thumb are not boxed as icons, while a real icon beside them is; a text line set at an
angle (a map's street name) is not read as the screen's text."""

import numpy as np
from PIL import Image, ImageDraw

from periguru.perception.ocr_boxes import upright
from periguru.perception.uied import UiedDetector

WIDTH, HEIGHT = 1080, 2340


def _screen() -> np.ndarray:
    picture = Image.new("RGB", (WIDTH, HEIGHT), (18, 18, 18))
    draw = ImageDraw.Draw(picture)
    draw.arc((500, -300, 1500, 700), 90, 250, fill=(32, 32, 32), width=60)  # the watermark
    draw.rounded_rectangle((60, 1000, 1020, 1016), radius=8, fill=(120, 120, 120))  # the track
    draw.rectangle((600, 968, 612, 1048), fill=(250, 200, 120))  # the thumb: one upright stroke
    draw.ellipse((100, 1400, 160, 1460), fill=(230, 230, 230))  # a real icon
    return np.asarray(picture)


def test_a_faint_watermark_and_a_thin_thumb_are_no_icons_and_a_real_icon_is():
    elements = UiedDetector().detect(_screen())
    icons = [e.box for e in elements if e.cls == "Icon"]
    assert any(b.x0 <= 130 <= b.x1 and b.y0 <= 1430 <= b.y1 for b in icons)
    assert not [b for b in icons if b.y1 < 800], "the watermark"
    assert not [b for b in icons if b.x0 <= 606 <= b.x1 and b.y0 <= 1008 <= b.y1], "the thumb"


def test_a_slanted_text_line_is_not_upright():
    level = [[10, 10], [200, 12], [200, 40], [10, 38]]
    street = [[10, 100], [200, 40], [210, 70], [20, 130]]  # ~18 degrees
    assert upright(level) and not upright(street)
