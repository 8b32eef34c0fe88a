"""The ground truth a detector alone is scored on: a simulated phone's atomic widgets (text, icons,
images, buttons, fields, switches, keyboard keys, system-bar contents) as the `yolov5` detector
learns them (periguru.training.yolo.data.labels_of), without the list-item hints, and named as
perception names them (a keyboard key is reported as a TextButton)."""

from __future__ import annotations

from typing import Any

from ..geometry import Box
from .scoring import Truth


def widget_truths(phone: Any) -> list[Truth]:
    from ..perception.hints import HINTS
    from ..perception.yolo.class_map import PERCEPTION_CLASS
    from ..perception.yolo.classes import CLASSES
    from ..training.yolo.data import labels_of

    truths: list[Truth] = []
    for row in labels_of(phone, 1.0).tolist():
        learnt = CLASSES[int(row[0])]
        if learnt in HINTS:
            continue
        cls = PERCEPTION_CLASS.get(learnt.lower()) or learnt
        truths.append(Truth(cls, Box(*row[1:5]), rank=len(truths)))
    return truths
