"""Detector `uied`: classic computer vision in the spirit of UIED, no weights.

Gradient binarisation, connected components, separators dropped, pieces merged (strokes of an
icon, letters of a word), components nested, then each named by geometry. It works on a copy
`work_width` pixels wide and every threshold is a share of the screen width."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ... import hookimpl
from ...elements import Element
from ...errors import PluginError
from ..icon_boxes import ICON_PAD, icon_box
from .classify import Rules, classify
from .components import Component, components, is_separator
from .dots import page_indicators
from .edges import edge_map, step_map, without_bar_tops, work_copy
from .grouping import merge_pieces, nest
from .overlays import split_overlays
from .shape import fill_ratio
from .soft_edges import soft_outlines, with_outlines
from .texture import TextureContext, framed, grainy

KEY_MIN = 0.05  # of the width: a framed box this large (a key, a card, a photo) keeps its insides
BAR_DEPTH = 0.008  # of the width (~3 dp): flat rows under the top edge of a bar or a keyboard


class UiedDetector:
    def __init__(
        self,
        work_width: int = 540,
        min_step: int = 10,
        min_side: float = 0.006,
        merge_gap: float = 0.006,
        icon_max: float = 0.14,
        text_max_height: float = 0.07,
        field_max_height: float = 0.17,
        icon_pad: float = ICON_PAD,
        # work px each side for outlines too soft for min_step: 6 helps camera frames (blurred
        # fields), but changed a decision on a clean screenshot (gen003.text), so it is off by default
        soft_reach: int = 0,
        soft_min_long: float = 0.14,
        soft_min_short: float = 0.1,
        # pictures (photos, wallpapers, noise): their insides, where this share of a window (a share
        # of the width) steps >= texture_step, lose their edges (0 turns it off); around them, where
        # texture_loose of a window steps, a component is kept only with an outline this contrasted
        texture_density: float = 0.8,
        texture_loose: float = 0.6,
        texture_step: int = 3,
        texture_window: float = 0.028,
        texture_min_side: float = 0.06,
        texture_contrast: float = 60,
        texture_edge_step: int = 40,
        texture_background: float = 0.25,
    ):
        if work_width < 64:
            raise PluginError(f"detector 'uied': work_width must be at least 64 px, got {work_width}")
        self.work_width, self.min_step = work_width, min_step
        self.min_side, self.merge_gap, self.icon_pad = min_side, merge_gap, icon_pad
        self.soft_reach, self.soft_min_long, self.soft_min_short = soft_reach, soft_min_long, soft_min_short
        self.texture_density, self.texture_loose, self.texture_step = texture_density, texture_loose, texture_step
        self.texture_window, self.texture_min_side, self.texture_contrast = (
            texture_window,
            texture_min_side,
            texture_contrast,
        )
        self.texture_edge_step, self.texture_background = texture_edge_step, texture_background
        self.rules = Rules(
            icon_max=icon_max, text_max_height=text_max_height, field_max_height=field_max_height, min_step=min_step
        )

    def detect(self, image: np.ndarray) -> list[Element]:
        small, scale = work_copy(image, self.work_width)
        width = float(small.shape[1])
        screen_area = float(small.shape[0] * small.shape[1])
        steps = step_map(small)
        edges = edge_map(small, self.min_step, steps)
        cut = without_bar_tops(edges, small, max(2, round(BAR_DEPTH * width)))
        camera_grain = grainy(steps)
        texture = None if camera_grain else self._texture(steps, width)
        pictures: set[tuple] = set()
        if texture is not None:
            faint = texture.faint_edges(edges, self.texture_edge_step, max(3, round(0.08 * width)))
            for c in self._parts(cut, width):
                if c.box.area > self.rules.screen_share_max * screen_area:
                    continue
                set_apart = texture.set_apart(c.box, self.rules.screen_share_max * screen_area)
                if set_apart or (min(c.box.width, c.box.height) > KEY_MIN * width and framed(edges, c.box)):
                    x0, y0, x1, y1 = c.box.rounded()
                    faint[y0:y1, x0:x1] = False  # a picture set on the page keeps what it shows
                    if set_apart and min(c.box.width, c.box.height) > self.rules.icon_max * width:
                        pictures.add(c.box.rounded())
            edges[faint] = 0
            cut[faint] = 0
        parts = self._parts(cut, width)
        if self.soft_reach > 1:
            soft = soft_outlines(
                small,
                self.min_step,
                self.soft_reach,
                self.soft_min_long * width,
                self.soft_min_short * width,
                parts,
                self.rules.screen_share_max,
            )
            if soft:
                edges = with_outlines(edges, soft)
                cut = with_outlines(cut, soft)
                parts = self._parts(cut, width)
                for c in parts:
                    c.soft = any(c.box.iou(b) >= 0.9 for b in soft)
        for c in parts:
            c.picture = c.box.rounded() in pictures
        parts = merge_pieces(parts, self.merge_gap * width, self.rules.icon_max * width)
        if texture is not None:
            least = self.rules.speck_max * width
            parts = [c for c in parts if not texture.is_piece(c.box, self.texture_contrast, least)]
        indicators, parts = page_indicators(parts, 0.03 * width, 0.01 * width)
        found = [self._element("PageIndicator", c, edges, scale, image) for c in indicators]
        todo = nest(parts)
        rules = replace(self.rules, faint_step=0) if camera_grain else self.rules  # a camera's faint blur
        while todo:
            comp = todo.pop()
            cls, owns_insides = classify(comp, small, edges, screen_area, rules)
            if cls is not None:
                found.append(self._element(cls, comp, edges, scale, image))
            if not owns_insides:
                todo.extend(comp.inside)
        return split_overlays(found, image)  # a FAB or a heart on a picture: its own element

    def _parts(self, cut: np.ndarray, width: float) -> list[Component]:
        """The components of the edge map, separators left out."""
        thin = 0.004 * width + 1
        return [c for c in components(cut, self.min_side * width) if not is_separator(c.box, width, thin=thin)]

    def _texture(self, steps: np.ndarray, width: float) -> TextureContext | None:
        if self.texture_density <= 0:
            return None
        window = max(3, round(self.texture_window * width) | 1)
        texture = TextureContext(
            steps,
            self.texture_step,
            self.min_step,
            window,
            self.texture_density,
            self.texture_loose,
            self.texture_min_side * width,
            self.texture_background,
        )
        return texture if texture.any else None

    def _element(self, cls: str, comp: Component, edges: np.ndarray, scale: float, image: np.ndarray) -> Element:
        box = comp.box
        if cls == "Icon" and not (comp.inside and fill_ratio(edges, box) >= 0.9):
            box = icon_box(box, self.icon_pad)  # a glyph's ink, not a shape with exact edges (a key, a FAB)
        box = box.scaled(scale).clipped(image.shape[1], image.shape[0])
        return Element(0, cls, box, source="uied")


@hookimpl
def register_detectors(register):
    register("uied", UiedDetector)
