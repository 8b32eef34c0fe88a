"""What perception calls each class a detector may have been trained on: this project's, VINS's
(the paper's dataset) and RICO's semantic classes. One table; names compare without case, spaces,
`_` and `-` ("Background Image" = "BackgroundImage" = "background_image").

A class mapped to None is dropped: perception finds those itself (the toolbar and tab rows from the
widgets in them, the system bars, the keyboard from its keys) or they are no one thing on the screen.
`Modal`, `Drawer` and `BackgroundImage` stay containers (the screen document nests what lies in them;
a background kept apart from `Image`, which list grouping takes for a card); `Block` is the card hint
list grouping uses (see perception/hints.py)."""

from __future__ import annotations

import logging

from ...errors import PluginError
from ..hints import BLOCK

PERCEPTION_CLASS: dict[str, str | None] = {
    # the classes perception uses (this project's model, VINS)
    "text": "Text",
    "icon": "Icon",
    "image": "Image",
    "textbutton": "TextButton",
    "edittext": "EditText",
    "switch": "Switch",
    "checkedtextview": "CheckedTextView",
    "pageindicator": "PageIndicator",
    "modal": "Modal",
    "drawer": "Drawer",
    "backgroundimage": "BackgroundImage",
    # other names for them (VINS's paper names, RICO, Android widget names)
    "checkedview": "CheckedTextView",
    "inputfield": "EditText",
    "textfield": "EditText",
    "popupwindow": "Modal",
    "slidingmenu": "Drawer",
    "togglebutton": "Switch",
    "textview": "Text",
    "imageview": "Image",
    "video": "Image",
    "mapview": "Image",
    "button": "TextButton",
    "imagebutton": "Icon",
    "input": "EditText",
    "onoffswitch": "Switch",
    "toggle": "Switch",
    "checkbox": "CheckedTextView",
    "radiobutton": "CheckedTextView",
    "pagerindicator": "PageIndicator",
    "key": "TextButton",  # this project's keyboard key: found by its look, reported as a button
    # list items and cards: the hint list grouping uses
    "block": BLOCK,
    "listitem": BLOCK,
    "card": BLOCK,
    # found by perception itself, or no one widget: dropped
    "uppertaskbar": None,
    "toolbar": None,
    "bottomnavigation": None,
    "buttonbar": None,
    "multitab": None,
    "webview": None,
}
UNKNOWN_CHOICES = ("keep", "drop")


def normalised(name: str) -> str:
    return "".join(ch for ch in name.lower() if ch not in " _-")


def perception_classes(names: list[str], unknown: str, model: str) -> list[str | None]:
    """The class perception reports for each of the model's classes, None where it is dropped. A name
    the table does not know is kept as it is (`unknown="keep"`) or dropped (`"drop"`), with one
    warning that lists them."""
    if unknown not in UNKNOWN_CHOICES:
        raise PluginError(
            f"detector 'yolov5': unknown_classes must be one of {', '.join(UNKNOWN_CHOICES)}, got {unknown!r}"
        )
    classes: list[str | None] = []
    strangers = []
    for name in names:
        key = normalised(name)
        if key in PERCEPTION_CLASS:
            classes.append(PERCEPTION_CLASS[key])
        else:
            strangers.append(name)
            classes.append(name if unknown == "keep" else None)
    if strangers:
        what = "kept under their own names" if unknown == "keep" else "dropped"
        other = "drop" if unknown == "keep" else "keep"
        logging.getLogger(__name__).warning(
            "detector 'yolov5': %s has classes perception does not know, %s: %s "
            "(detector.unknown_classes=%s to %s them)",
            model,
            what,
            ", ".join(strangers),
            other,
            other,
        )
    return classes
