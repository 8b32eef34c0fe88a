"""Training screens for the detector, drawn by the simulated phone with their ground truth.

A share `varied` of them are varied screens (periguru.sim.layout.varied: launcher home screens, iOS
and Android chrome, ads, pictures, many fonts and scripts, at real phones' sizes); of the rest, half
are the ten apps' screens (as they open, scrolled, with the keyboard up, one item opened), half
procedurally generated app screens, each in a random training theme (never a held-out one) at
1080x2340 or 720x1600. The same seed gives the same screens."""

from __future__ import annotations

import random
from dataclasses import dataclass

import numpy as np

from ...perception.hints import BLOCK
from ...perception.yolo.classes import CLASSES, training_class
from ...perception.yolo.letterbox import letterbox
from ..screens import SIZES, generated_phone, training_themes

MIN_DP = 4.0  # as the perception benchmark: thinner nodes are not elements, and list items
MIN_ITEM_DP = 16.0  # scrolled almost out of sight are not items


@dataclass
class Sample:
    image: np.ndarray  # letterboxed, (height, width, 3) uint8
    labels: np.ndarray  # (n, 5) float32: class, x0, y0, x1, y1 in the letterboxed image's pixels
    name: str


def labels_of(phone, scale: float) -> np.ndarray:
    least = MIN_DP * phone.width / 411.43
    rows = []

    def visit(nodes):
        for node in nodes:
            cls = training_class(node)
            box = node.bounds
            smallest = MIN_ITEM_DP * phone.width / 411.43 if cls == BLOCK else least
            if cls is not None and box.width >= smallest and box.height >= smallest:
                rows.append((CLASSES.index(cls), box.x0 * scale, box.y0 * scale, box.x1 * scale, box.y1 * scale))
            visit(node.children)

    visit(phone.hierarchy())
    return np.asarray(rows, np.float32).reshape(-1, 5)


def _app_phone(rng: random.Random, theme: str, size):
    from ...sim.runtime.phone import Phone
    from ...sim.spec.apps import app_ids, get_app

    app = rng.choice(app_ids())
    screen = rng.choice(list(get_app(app).screens))
    phone = Phone(app, theme=theme, size=size, seed=rng.randrange(1000), start=screen)
    phone.screenshot()
    move = rng.random()
    nodes = phone.nodes()
    if move < 0.25:
        field = next((n for n in nodes if n.vins == "EditText" and n.on_tap), None)
        if field is not None:
            phone.tap(field.bounds.center.x, field.bounds.center.y)
    elif move < 0.5:
        item = next((n for n in nodes if n.vins == "ListItem" and n.on_tap), None)
        if item is not None:
            phone.tap(item.bounds.center.x, item.bounds.center.y)
    elif move < 0.75:
        x, y = phone.width / 2, phone.height * 0.7
        phone.swipe(x, y, x, y - rng.uniform(0.1, 0.5) * phone.height, duration=0.4)
    return phone


def varied_labels(truth, scale: float) -> np.ndarray:
    rows = [(CLASSES.index(cls), b.x0 * scale, b.y0 * scale, b.x1 * scale, b.y1 * scale) for cls, b in truth]
    return np.asarray(rows, np.float32).reshape(-1, 5)


def _varied_sample(rng: random.Random, input_size, index: int) -> Sample:
    from ...sim.layout.varied.screen import varied_screen

    pixels, truth = varied_screen(rng)
    image, scale = letterbox(pixels, input_size)
    return Sample(image, varied_labels(truth, scale), f"varied/{index}/{pixels.shape[1]}x{pixels.shape[0]}")


def samples(count: int, seed: int, input_size: tuple[int, int], varied: float = 0.0):
    """`count` samples, a share `varied` of them varied screens; screens that cannot be drawn are
    replaced by others."""
    rng = random.Random(f"periguru-yolo:{seed}")
    varied_rng = random.Random(f"periguru-yolo-varied:{seed}")
    themes = training_themes()
    made = attempts = apps = 0
    while made < count:
        attempts += 1
        if attempts > 3 * count + 10:
            raise RuntimeError(f"only {made} of {count} training screens could be drawn")
        if varied and varied_rng.random() < varied:
            try:
                sample = _varied_sample(varied_rng, input_size, made)
            except Exception:  # a layout that does not fit its screen (a bug to fix, not a reason to stop)
                continue
            yield sample
            made += 1
            continue
        theme, size = rng.choice(themes), rng.choice(SIZES)
        try:
            if apps % 2 == 0:
                phone, name = _app_phone(rng, theme, size), "app"
            else:
                phone = generated_phone(rng, theme, size, f"train{made:05d}", f"<training screen {made}>")
                name = "generated"
            pixels = phone.screenshot()
        except Exception:  # a screen that needs state it was not given
            continue
        image, scale = letterbox(pixels, input_size)
        yield Sample(image, labels_of(phone, scale), f"{name}/{phone.app.id}/{phone.screen_name}/{theme}")
        made += 1
        apps += 1
