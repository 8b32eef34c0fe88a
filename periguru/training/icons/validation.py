"""Held-out icons: the Icon nodes of the ten apps' screens in the held-out themes (every screen an
app starts on, in turn through those themes, and the screen its first list item opens) and of
generated screens in those themes, cut out at the node's own box; and what the `uied` detector
calls icons there, labelled as for training (`screens.detected_crops`)."""

from __future__ import annotations

import itertools
import random

from ...evaluation.held_out import HELD_OUT_THEMES
from ...perception.icons.preprocess import icon_input
from ..screens import SIZES, generated_phone
from .screens import Crops, detected_crops, icon_nodes, system_bars, visible_glyphs


def held_out_phones(per_screen: int = 2, size=(1080, 2340)):
    from ...sim.runtime.phone import Phone
    from ...sim.spec.apps import app_ids, get_app

    k = 0
    for app in app_ids():
        for screen in get_app(app).screens:
            for _ in range(per_screen):
                theme = HELD_OUT_THEMES[k % len(HELD_OUT_THEMES)]
                k += 1
                try:
                    phone = Phone(app, theme=theme, size=size, start=screen)
                    phone.screenshot()
                except Exception:  # a screen that needs state it was not given
                    continue
                yield phone
                item = next((n for n in phone.nodes() if n.vins == "ListItem" and n.on_tap), None)
                if item is not None:
                    opened = Phone(app, theme=theme, size=size, start=screen)
                    opened.tap(item.bounds.center.x, item.bounds.center.y)
                    if opened.screen_name != screen:
                        try:
                            opened.screenshot()
                        except Exception:
                            continue
                        yield opened


def held_out_generated(count: int, seed: int):
    rng = random.Random(f"periguru-icons-validation:{seed}")
    made = attempts = 0
    while made < count and attempts < 3 * count + 10:
        attempts += 1
        try:
            number = 90000 + attempts
            phone = generated_phone(
                rng,
                rng.choice(HELD_OUT_THEMES),
                rng.choice(SIZES),
                f"icons{number:05d}",
                f"<icon training screen {number}>",
            )
            phone.screenshot()
        except Exception:
            continue
        made += 1
        yield phone


def validation_crops(
    classes, side: int, per_screen: int = 2, generated: int = 60, seed: int = 0, limit: int = 0
) -> tuple[Crops, Crops, Crops]:
    """(crops at the Icon nodes' boxes, at the detector's boxes on glyphs, at its boxes on no glyph)
    of the apps' screens and `generated` generated ones, the first `limit` of those (0: all)."""
    from ...perception.uied import UiedDetector

    index, background = classes.index, classes.background
    detector, rng = UiedDetector(), random.Random(f"periguru-icons-validation-boxes:{seed}")
    at_nodes, detected = Crops(side), Crops(side)
    phones = itertools.chain(held_out_phones(per_screen), held_out_generated(generated, seed))
    for phone in itertools.islice(phones, limit or None):
        image = phone.screenshot()
        glyphs = visible_glyphs(phone)
        nodes = [n for n in icon_nodes(phone, glyphs) if n.icon in index]
        for node in nodes:
            at_nodes.add(icon_input(image, node.bounds, side), index[node.icon])
        detected_crops(detector, image, nodes, glyphs, system_bars(phone), index, background, rng, side, detected)
    on_glyphs, on_nothing = Crops(side), Crops(side)
    for crop, k in zip(detected.images, detected.classes):
        (on_nothing if k == background else on_glyphs).add(crop, k)
    return at_nodes, on_glyphs, on_nothing
