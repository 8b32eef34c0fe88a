"""Runs the perception stages in order and numbers the result in reading order.

    detector -> system bars, keyboard -> OCR of the app's part -> merge -> toolbar, tabs, flat
    text buttons -> icon labeller -> clusterer (lists) -> labels into their buttons -> sorter

The detector runs first: the system bars and a soft keyboard are found from its widgets, so that
OCR, the costliest stage, reads only the app's part of the screen."""

from __future__ import annotations

import time

import numpy as np

from ..elements import Element
from ..geometry import Box
from ..screen import Screen
from ..stages import Clusterer, Detector, IconLabeller, Ocr, Sorter
from .chrome import (
    app_bar,
    bar_scale,
    clock_row_bottom,
    nav_bar_top,
    status_bar_bottom,
    tab_row,
    within,
    without_bar_shape,
)
from .glued_icons import unglued
from .hints import without_hints
from .image_checks import checked_image
from .keyboard import find_keyboard, keyboard_element, outside_keyboard
from .maps import map_pictures
from .merge import absorb_labels, merge_text_and_widgets
from .text_buttons import promote_text_buttons

MIN_OCR_HEIGHT = 8


class Perception:
    def __init__(
        self, detector: Detector, ocr: Ocr, icon_labeller: IconLabeller, clusterer: Clusterer, sorter: Sorter
    ) -> None:
        self.detector, self.ocr, self.icon_labeller = detector, ocr, icon_labeller
        self.clusterer, self.sorter = clusterer, sorter

    def perceive(self, image: np.ndarray) -> Screen:
        image = checked_image(image)
        size = (int(image.shape[1]), int(image.shape[0]))
        timings: dict[str, float] = {}

        def timed(stage, call, *args):
            start = time.perf_counter()
            result = call(*args)
            timings[stage] = timings.get(stage, 0.0) + (time.perf_counter() - start) * 1000
            return result

        widgets = timed("detector", self.detector.detect, image)
        top, bottom = status_bar_bottom(widgets, size), nav_bar_top(widgets, size)
        widgets = within(widgets, top, bottom)
        keyboard = timed("keyboard", find_keyboard, widgets, size, image)
        widgets = outside_keyboard(widgets, keyboard)
        app_area = Box(0, top, size[0], keyboard.y0 if keyboard else bottom)
        texts = timed("ocr", read_area, self.ocr, image, app_area)
        texts = outside_keyboard(within(texts, top, bottom), keyboard)
        texts = unglued(image, texts, widgets)  # an icon OCR took into a line stays an icon
        elements = timed("merge", merge_text_and_widgets, widgets, texts, size)

        scale = bar_scale(top, size)  # from the bar's icons: a bar found by its clock may be a tall one
        top = clock_row_bottom(elements, size, top)
        elements = within(elements, top, bottom)
        toolbar = app_bar(elements, size, top, scale)
        elements = without_bar_shape(elements, toolbar)
        elements = map_pictures(image, elements, size, toolbar.box.y1 if toolbar else top)  # a map: one Image
        body_top = tab_row(elements, size, toolbar.box.y1 if toolbar else top, scale)
        elements = promote_text_buttons(image, elements, size)
        elements = timed("icon_labeller", self.icon_labeller.label, image, elements)
        chrome = [e for e in elements if e.box.center.y < body_top]  # no lists in the bars
        body = [e for e in elements if e.box.center.y >= body_top]
        elements = chrome + timed("clusterer", self.clusterer.group, body, size)
        elements = absorb_labels(without_hints(elements))
        elements += [bar for bar in (toolbar, keyboard and keyboard_element(keyboard)) if bar is not None]

        tree = timed("sorter", self.sorter.arrange, elements, size)
        return Screen(
            image=image,
            width=size[0],
            height=size[1],
            elements=tree,
            order=number_in_reading_order(tree),
            timings=timings,
        )


def read_area(ocr, image: np.ndarray, area: Box) -> list[Element]:
    """OCR one band of the screen; boxes come back in the whole screen's pixels."""
    x0, y0, x1, y1 = (int(v) for v in area.rounded())
    if y1 - y0 < MIN_OCR_HEIGHT or x1 - x0 < MIN_OCR_HEIGHT:
        return []
    texts = ocr.read(np.ascontiguousarray(image[y0:y1, x0:x1]))
    for text in texts:
        text.box = text.box.shifted(x0, y0)
    return texts


def number_in_reading_order(tree: list[Element]) -> list[int]:
    """Give every element its id by a depth-first walk of the arranged tree: ids are reading order."""
    order = []
    for element in (e for root in tree for e in root.walk()):
        element.id = len(order) + 1
        order.append(element.id)
    return order
