"""What the `yolov5` detector learns to find: the phone's atomic widgets, named as the rest of
perception names them, and list items as `Block` hints (as `uied` marks cards) for list grouping.
Groups (lists, toolbars, the keyboard) are built later from these."""

from __future__ import annotations

from ..hints import BLOCK

CLASSES = (
    "Text",
    "Icon",
    "Image",
    "TextButton",
    "EditText",
    "Switch",
    "CheckedTextView",
    "PageIndicator",
    "Key",
    BLOCK,
)
# A keyboard key is found as a key (its own look) but reported as a TextButton: class_map.PERCEPTION_CLASS.
_SYSTEM_BAR_CLASSES = {"android.widget.TextView": "Text", "android.widget.ImageView": "Icon"}


def training_class(node) -> str | None:
    """The class a ground-truth node is learnt as, None for containers and groups."""
    if node.vins in CLASSES:
        return node.vins
    if node.vins == "ListItem":
        return BLOCK
    if node.vins:
        return None
    if node.cls.endswith("Keyboard$Key"):
        return "Key"
    return _SYSTEM_BAR_CLASSES.get(node.cls)  # status and navigation bar contents carry no vins
