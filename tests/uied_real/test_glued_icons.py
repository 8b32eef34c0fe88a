"""An icon OCR took into a text line (a flag before a country, a setting's icon before its name)
stays an icon, and the line's box starts at its letters; a capital that the detector boxed on
its own is no icon and leaves the line as it was."""

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perception.glued_icons import unglued

ROBOTO = "/usr/share/fonts/truetype/roboto/unhinted/RobotoTTF/Roboto-Regular.ttf"


def _line(text: str, icon: bool):
    """A white strip with an optional filled square, then `text` after a 0.5 em gap."""
    picture = Image.new("RGB", (600, 60), "white")
    draw = ImageDraw.Draw(picture)
    font = ImageFont.truetype(ROBOTO, 32)
    x = 10
    if icon:
        draw.rounded_rectangle((10, 14, 42, 46), radius=6, fill=(30, 120, 220))
        x = 58
    draw.text((x, 30), text, font=font, fill="black", anchor="lm")
    right = x + draw.textlength(text, font=font)
    return np.asarray(picture), Box(8, 8, right + 2, 52)


def test_an_icon_before_a_label_is_cut_off_the_line():
    image, box = _line("Phone on vibrate", icon=True)
    text = Element(0, "Text", box, text="Phone on vibrate")
    icon = Element(0, "Icon", Box(8, 12, 44, 48))
    unglued(image, [text], [icon])
    assert 50 <= text.box.x0 <= 62 and text.box.x1 == box.x1


def test_an_icon_read_as_a_letter_loses_that_letter_too():
    image, box = _line("Edit device", icon=True)
    text = Element(0, "Text", box, text="X Edit device")
    unglued(image, [text], [Element(0, "Icon", Box(8, 12, 44, 48))])
    assert text.text == "Edit device" and text.box.x0 >= 50


def test_a_first_letter_boxed_alone_leaves_the_line_whole():
    image, box = _line("Wake up", icon=False)
    text = Element(0, "Text", box, text="Wake up")
    letter = Element(0, "Icon", Box(8, 14, 42, 46))  # the W, boxed as a glyph
    unglued(image, [text], [letter])
    assert text.box == box
