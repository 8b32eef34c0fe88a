"""Detector `uied`: classic computer vision in the spirit of UIED, no weights.

Gradient binarisation, connected components, separators dropped, pieces merged (strokes of an
icon, letters of a word), components nested, then each named by geometry. It works on a copy
`work_width` pixels wide and every threshold is a share of the screen width."""

from __future__ import annotations

import numpy as np

from ... import hookimpl
from ...elements import Element
from ...errors import PluginError
from ..icon_boxes import ICON_PAD, icon_box
from .classify import Rules, classify
from .components import Component, components, is_separator
from .dots import page_indicators
from .edges import edge_map, without_bar_tops, work_copy
from .grouping import merge_pieces, nest
from .shape import fill_ratio
from .soft_edges import soft_outlines, with_outlines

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
    ):
        if work_width < 64:
            raise PluginError(f"detector 'uied': work_width must be at least 64 px, got {work_width}")
        self.work_width, self.min_step = work_width, min_step
        self.min_side, self.merge_gap, self.icon_pad = min_side, merge_gap, icon_pad
        self.soft_reach, self.soft_min_long, self.soft_min_short = soft_reach, soft_min_long, soft_min_short
        self.rules = Rules(
            icon_max=icon_max, text_max_height=text_max_height, field_max_height=field_max_height, min_step=min_step
        )

    def detect(self, image: np.ndarray) -> list[Element]:
        small, scale = work_copy(image, self.work_width)
        width = float(small.shape[1])
        edges = edge_map(small, self.min_step)
        cut = without_bar_tops(edges, small, max(2, round(BAR_DEPTH * width)))
        parts = [
            c for c in components(cut, self.min_side * width) if not is_separator(c.box, width, thin=0.004 * width + 1)
        ]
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
                parts = [
                    c
                    for c in components(cut, self.min_side * width)
                    if not is_separator(c.box, width, thin=0.004 * width + 1)
                ]
                for c in parts:
                    c.soft = any(c.box.iou(b) >= 0.9 for b in soft)
        parts = merge_pieces(parts, self.merge_gap * width, self.rules.icon_max * width)
        indicators, parts = page_indicators(parts, 0.03 * width, 0.01 * width)
        found = [self._element("PageIndicator", c, edges, scale, image) for c in indicators]
        screen_area = float(small.shape[0] * small.shape[1])
        todo = nest(parts)
        while todo:
            comp = todo.pop()
            cls, owns_insides = classify(comp, small, edges, screen_area, self.rules)
            if cls is not None:
                found.append(self._element(cls, comp, edges, scale, image))
            if not owns_insides:
                todo.extend(comp.inside)
        return found

    def _element(self, cls: str, comp: Component, edges: np.ndarray, scale: float, image: np.ndarray) -> Element:
        box = comp.box
        if cls == "Icon" and not (comp.inside and fill_ratio(edges, box) >= 0.9):
            box = icon_box(box, self.icon_pad)  # a glyph's ink, not a shape with exact edges (a key, a FAB)
        box = box.scaled(scale).clipped(image.shape[1], image.shape[0])
        return Element(0, cls, box, source="uied")


@hookimpl
def register_detectors(register):
    register("uied", UiedDetector)
