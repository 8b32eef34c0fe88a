"""Icons as the phone shows them: on screens of the ten apps (as they open, scrolled, with the
keyboard up, after a tap on an item or an icon) and on generated screens, in training themes only.

Each screen gives crops of its Icon nodes (labelled by the glyph the node shows, cut out as the
node's box and as detector-like boxes) and of what the `uied` detector calls an icon there: the
glyph it covers, or `NOT_AN_ICON` where it covers no glyph at all (an avatar, a piece of a photo)."""

from __future__ import annotations

import random
from dataclasses import dataclass, field

import numpy as np

from ...geometry import Box
from ...perception.icons.preprocess import icon_input
from ..screens import SIZES, generated_phone, training_themes
from .boxes import detector_like, ink_box

MIN_SIDE = 8  # pixels: smaller icons are not learnt
COVERED = 0.3  # share of a glyph hidden by something drawn later (a drawer, a dialog)
NEGATIVES_PER_SCREEN = 4


@dataclass
class Crops:
    side: int
    images: list[np.ndarray] = field(default_factory=list)  # (side, side) float32 each
    classes: list[int] = field(default_factory=list)

    def add(self, image: np.ndarray, k: int) -> None:
        self.images.append(image)
        self.classes.append(k)

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """(n, side, side) uint8, (n,) class indices."""
        images = np.stack(self.images) if self.images else np.zeros((0, self.side, self.side), np.float32)
        return np.round(images * 255).astype(np.uint8), np.asarray(self.classes, np.int64)


def visible_glyphs(phone) -> list[tuple[Box, str]]:
    """(box, name) of every glyph drawn whole and not hidden by what was drawn after it."""
    from ...sim.render.canvas import IconOp, ImageOp, Rect

    ops = phone.layout().ops
    found = []
    for i, op in enumerate(ops):
        if not isinstance(op, IconOp) or op.box.area <= 0:
            continue
        if op.clip is not None and op.clip.ioa(op.box) < 0.99:
            continue
        hidden = sum(
            _drawn(later).intersection(op.box)
            for later in ops[i + 1 :]
            if isinstance(later, (Rect, ImageOp)) and getattr(later, "alpha", 1.0) >= 0.6
        )
        if hidden < COVERED * op.box.area:
            found.append((op.box, op.name))
    return found


def _drawn(op) -> Box:
    """Where an operation really paints: its box within its clip."""
    box, clip = op.box, op.clip
    if clip is None:
        return box
    x0, y0 = max(box.x0, clip.x0), max(box.y0, clip.y0)
    return Box(x0, y0, max(x0, min(box.x1, clip.x1)), max(y0, min(box.y1, clip.y1)))


def icon_nodes(phone, glyphs) -> list:
    """Icon nodes big enough to learn from whose glyph is on screen inside them."""
    from ...sim.runtime.node import walk_all

    nodes = []
    for node in walk_all(phone.hierarchy()):
        box = node.bounds
        if node.vins != "Icon" or not node.icon or min(box.width, box.height) < MIN_SIDE:
            continue
        if any(name == node.icon and box.ioa(g) >= 0.9 for g, name in glyphs):
            nodes.append(node)
    return nodes


def system_bars(phone) -> list[Box]:
    """The status and navigation bars: perception drops what lies there before icons are labelled."""
    return [n.bounds for n in phone.hierarchy() if n.resource_id.endswith(("status_bar", "navigation_bar_frame"))]


def detected_crops(
    detector,
    image,
    nodes,
    glyphs,
    bars,
    index: dict[str, int],
    background: int,
    rng: random.Random,
    side: int,
    out: Crops,
) -> None:
    """What the detector calls icons: a box on a visible glyph (or Icon node) learns that glyph, a
    box near no glyph (and out of the system bars) learns `background`, any other box nothing."""
    every_glyph = [g for g, _ in glyphs] + [n.bounds for n in nodes] + bars
    negatives = []
    for element in detector.detect(image):
        if element.cls != "Icon" or min(element.box.width, element.box.height) < MIN_SIDE:
            continue
        box = element.box
        named = [(box.iou(n.bounds), n.icon) for n in nodes] + [(box.iou(g), name) for g, name in glyphs]
        overlap, name = max(named, default=(0.0, ""))
        if overlap >= 0.5:
            if name in index:
                out.add(icon_input(image, box, side), index[name])
        elif all(box.intersection(g) < 0.1 * min(g.area, box.area) for g in every_glyph):
            negatives.append(box)
    for box in rng.sample(negatives, min(len(negatives), NEGATIVES_PER_SCREEN)):
        out.add(icon_input(image, box, side), background)


def node_crops(image, nodes, index: dict[str, int], rng: random.Random, side: int, jitter: int, out: Crops) -> None:
    for node in nodes:
        if node.icon not in index:
            continue
        out.add(icon_input(image, node.bounds, side), index[node.icon])
        ink = ink_box(image, node.bounds)
        for _ in range(jitter):
            out.add(icon_input(image, detector_like(rng, node.bounds, ink), side), index[node.icon])


def _app_phone(rng: random.Random, theme: str, size):
    from ...sim.runtime.phone import Phone
    from ...sim.spec.apps import app_ids, get_app

    app = rng.choice(app_ids())
    phone = Phone(app, theme=theme, size=size, seed=rng.randrange(1000), start=rng.choice(list(get_app(app).screens)))
    phone.screenshot()
    move, nodes = rng.random(), phone.nodes()
    if move < 0.2:
        wanted = [n for n in nodes if n.vins == "EditText" and n.on_tap]
    elif move < 0.4:
        wanted = [n for n in nodes if n.vins == "ListItem" and n.on_tap]
    elif move < 0.7:
        wanted = [n for n in nodes if n.vins == "Icon" and n.on_tap]  # opens a drawer, a menu, a screen
    else:
        wanted = []
        if move < 0.85:
            x, y = phone.width / 2, phone.height * 0.7
            phone.swipe(x, y, x, y - rng.uniform(0.1, 0.5) * phone.height, duration=0.4)
    if wanted:
        node = rng.choice(wanted)
        phone.tap(node.bounds.center.x, node.bounds.center.y)
    return phone


def screen_crops(count: int, seed: int, classes, side: int, jitter: int = 2, progress=None) -> Crops:
    """Crops from `count` training screens, half the apps' and half generated ones; the same seed
    gives the same crops. `progress` is called once per screen drawn."""
    from ...perception.uied import UiedDetector

    rng = random.Random(f"periguru-icons-screens:{seed}")
    index, background = classes.index, classes.background
    detector, themes, out = UiedDetector(), training_themes(), Crops(side)
    made = attempts = 0
    while made < count and attempts < 3 * count + 10:
        attempts += 1
        theme, size = rng.choice(themes), rng.choice(SIZES)
        try:
            if made % 2 == 0:
                phone = _app_phone(rng, theme, size)
            else:
                phone = generated_phone(rng, theme, size, f"icons{made:05d}", f"<icon training screen {made}>")
            image = phone.screenshot()
        except Exception:  # a screen that needs state it was not given
            continue
        glyphs = visible_glyphs(phone)
        nodes = icon_nodes(phone, glyphs)
        node_crops(image, nodes, index, rng, side, jitter, out)
        detected_crops(detector, image, nodes, glyphs, system_bars(phone), index, background, rng, side, out)
        made += 1
        if progress is not None:
            progress()
    return out
