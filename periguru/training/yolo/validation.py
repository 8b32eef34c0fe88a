"""Validation screens for training: the ten apps' screens in the held-out themes, as the perception
benchmark draws them, so that picking the best epoch never looks at a training theme."""

from __future__ import annotations

import random

from ...evaluation.held_out import HELD_OUT_THEMES
from ...perception.yolo.letterbox import letterbox
from ..screens import SIZES
from .data import Sample, _app_phone, labels_of


def validation_samples(count: int, seed: int, input_size):
    rng = random.Random(f"periguru-yolo-validation:{seed}")
    made = attempts = 0
    while made < count and attempts < 3 * count + 10:
        attempts += 1
        try:
            phone = _app_phone(rng, rng.choice(HELD_OUT_THEMES), rng.choice(SIZES))
            pixels = phone.screenshot()
        except Exception:
            continue
        image, scale = letterbox(pixels, input_size)
        yield Sample(image, labels_of(phone, scale), f"validation/{phone.app.id}/{phone.screen_name}")
        made += 1
