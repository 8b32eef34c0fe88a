"""Runs the perception stages in order and numbers the result in reading order."""
from __future__ import annotations

import time

import numpy as np

from ..elements import Element
from ..screen import Screen
from .image_checks import checked_image
from .merge import merge_text_and_widgets


class Perception:
    def __init__(self, detector, ocr, icon_labeller, clusterer, sorter):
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
        texts = timed("ocr", self.ocr.read, image)
        elements = timed("merge", merge_text_and_widgets, widgets, texts, size)
        elements = timed("icon_labeller", self.icon_labeller.label, image, elements)
        elements = timed("clusterer", self.clusterer.group, elements, size)
        tree, _ = timed("sorter", self.sorter.arrange, elements, size)
        order = number_in_reading_order(tree)
        screen = Screen(image=image, width=size[0], height=size[1], elements=tree, order=order,
                        timings=timings)
        return screen


def number_in_reading_order(tree: list[Element]) -> list[int]:
    """Give every element its id by a depth-first walk of the arranged tree: ids are reading order."""
    order = []
    for element in (e for root in tree for e in root.walk()):
        element.id = len(order) + 1
        order.append(element.id)
    return order
