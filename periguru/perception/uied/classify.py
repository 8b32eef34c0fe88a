"""Name a component by its geometry: size, aspect, what it encloses and how it is laid out inside.

All sizes are shares of the screen width, so the rules hold at any resolution."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...geometry import Box
from ..hints import BLOCK
from .components import Component
from .shape import fill_ratio, filled, glyph_like, peak_step, shading_share

BAR_ASPECT = 0.2  # width over height: a stroke this thin is no icon (an "l" alone is OCR's)


@dataclass(frozen=True)
class Rules:
    icon_max: float = 0.14  # the largest icon side
    app_icon_max: float = 0.2  # the largest side of an app's icon (a tile holding its glyph)
    text_max_height: float = 0.07  # a line of glyphs is at most this tall
    field_max_height: float = 0.17  # buttons and text fields are at most this tall
    screen_share_max: float = 0.4  # a component covering more of the screen is a background
    shading: float = 0.1  # pictures change softly over this share of their flat parts
    min_step: int = 10  # the edge threshold the edge map was made with
    speck_max: float = 0.03  # a lone component this small (a share of the width) ...
    speck_step: int = 80  # ... whose ink steps less than this is a speck, not an icon
    faint_step: int = 24  # a lone shape whose ink steps less than this is decoration (0: off)


def _side_by_side(pieces: list[Box], height: float) -> bool:
    """At least two glyph-tall pieces, one after the other along a line (not stacked like ≡)."""
    tall = sorted((p for p in pieces if p.height >= 0.4 * height), key=lambda p: p.x0)
    if len(tall) < 2:
        return False
    stacked = sum(1 for a, b in zip(tall, tall[1:]) if min(a.x1, b.x1) - max(a.x0, b.x0) > 0.5 * min(a.width, b.width))
    return stacked <= len(tall) // 3


def text_like(comp: Component, width: float, rules: Rules) -> bool:
    box = comp.box
    if comp.inside or box.height > rules.text_max_height * width or box.width < 1.2 * box.height:
        return False
    return _side_by_side(comp.pieces, box.height) or box.width >= 2.5 * box.height


def _children_text(comp: Component, width: float, rules: Rules) -> list[Component]:
    return [c for c in comp.inside if text_like(c, width, rules)]


def _text_bearing_class(box: Box, contents: list[Component], width: float) -> str:
    """A field when its contents start at its left and it is wide, else a button."""
    inner = Box.union_all(c.box for c in contents)
    centred = abs(inner.center.x - box.center.x) <= 0.12 * box.width
    starts_left = inner.x0 - box.x0 <= 0.25 * box.width
    if box.width >= 0.45 * width and starts_left and not centred:
        return "EditText"
    return "TextButton"


def _holds_a_picture(comp: Component, width: float, rules: Rules) -> bool:
    """A softly outlined box is a picture when it holds something larger than an icon that is no
    line of text (a blurred photo's content); else its shading is only the camera's blur around a
    label or an icon."""
    return any(
        max(c.box.width, c.box.height) > rules.icon_max * width and not text_like(c, width, rules) for c in comp.inside
    )


def _switch(comp: Component, edges: np.ndarray, width: float) -> bool:
    """A pill-shaped track, maybe holding a round thumb at one of its ends."""
    box = comp.box
    aspect = box.width / max(box.height, 1.0)
    if not (1.4 <= aspect <= 2.6 and 0.04 * width <= box.height <= 0.1 * width and fill_ratio(edges, box) >= 0.7):
        return False
    if not comp.inside:
        return True
    if len(comp.inside) > 1:
        return False
    thumb = comp.inside[0].box
    round_ = 0.8 <= thumb.width / max(thumb.height, 1.0) <= 1.25 and thumb.height >= 0.4 * box.height
    at_end = abs(thumb.center.x - box.center.x) >= 0.15 * box.width  # an off thumb (16 of 52 dp) too
    return round_ and at_end and fill_ratio(edges, thumb) >= 0.7


def _app_icon(comp: Component, image: np.ndarray, edges: np.ndarray, width: float, rules: Rules) -> bool:
    """A launcher's app icon: a square (or round) closed tile larger than an icon glyph, holding
    only what is much smaller than itself and no line of text."""
    box = comp.box
    side, aspect = max(box.width, box.height), box.width / max(box.height, 1.0)
    if not (rules.icon_max * width < side <= rules.app_icon_max * width and 0.8 <= aspect <= 1.25):
        return False
    small = all(max(c.box.width, c.box.height) <= 0.75 * side for c in comp.inside)
    if not small or _children_text(comp, width, rules) or fill_ratio(edges, box) < 0.85:
        return False
    return filled(image, box)  # an outlined square around a glyph is a button; its glyph is the icon


def _check_box(comp: Component, edges: np.ndarray, width: float) -> bool:
    box = comp.box
    side, aspect = max(box.width, box.height), box.width / max(box.height, 1.0)
    return (
        0.8 <= aspect <= 1.25
        and 0.03 * width <= side <= 0.065 * width
        and len(comp.inside) <= 1
        and fill_ratio(edges, box) >= 0.9
    )


def classify(
    comp: Component, image: np.ndarray, edges: np.ndarray, screen_area: float, rules: Rules
) -> tuple[str | None, bool]:
    """(class, whether its insides belong to it); class None: a container whose insides stand alone."""
    box, width = comp.box, float(image.shape[1])
    if box.area > rules.screen_share_max * screen_area:
        return None, False
    if comp.picture:
        return "Image", True
    if (
        not comp.inside
        and max(box.width, box.height) <= rules.speck_max * width
        and peak_step(image, box) < rules.speck_step
    ):
        # a grain of a camera's noise, a photo's texture or a blurred divider's fragment: what a
        # phone renders this small (a glyph, a dot) steps far more from its background
        return None, True
    if not comp.inside and len(comp.pieces) == 1 and box.width <= BAR_ASPECT * box.height:
        return None, True  # one upright stroke: a slider's thumb, a text cursor, a divider's piece
    if not comp.inside and rules.faint_step and peak_step(image, box) < rules.faint_step:
        return None, True  # a background's watermark: nothing a phone shows as a control is this faint
    if text_like(comp, width, rules):
        return "Text", True
    if _switch(comp, edges, width):
        return "Switch", True
    if _check_box(comp, edges, width):
        return "CheckedTextView", True  # merge gives it its label, or makes it an Icon
    side, aspect = max(box.width, box.height), box.width / max(box.height, 1.0)
    fill = fill_ratio(edges, box)
    if comp.inside:
        texts = _children_text(comp, width, rules)
        if (
            side > rules.icon_max * width
            and fill >= 0.75
            and shading_share(image, edges, box, rules.min_step) >= rules.shading
            and (not comp.soft or _holds_a_picture(comp, width, rules))
        ):
            return "Image", True  # a picture, maybe with a caption over it
        if (
            box.height <= rules.field_max_height * width
            and fill >= 0.8
            and aspect >= 1.6
            and (texts or len(comp.inside) >= 2)
        ):
            # a label (and an icon) on a block: they stand alone until OCR has read the label
            return _text_bearing_class(box, comp.inside, width), False
        if _app_icon(comp, image, edges, width, rules):
            return "Icon", True
        if len(comp.inside) == 1 and not texts and aspect >= 1.5 and box.height <= 0.12 * width:
            return None, False  # a highlight behind one icon (the selected tab of a bottom bar)
        if side <= rules.icon_max * width and 0.5 <= aspect <= 2.0:
            return "Icon", True
        if fill >= 0.9 and box.width <= 0.98 * width:
            return BLOCK, False  # a card: what it holds stands alone; it may be a list's item
        return None, False  # a sheet or a panel
    if side <= rules.icon_max * width:
        return "Icon", True
    if side <= 2.2 * rules.icon_max * width and glyph_like(image, box):
        return "Icon", True  # a large glyph
    if aspect >= 3 and box.height <= rules.field_max_height * width and fill >= 0.85:
        return "EditText", True
    if fill >= 0.6:
        return "Image", True
    return None, True
