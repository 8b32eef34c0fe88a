"""The class names of a YOLO model a user brings: from the ONNX file's metadata (ultralytics writes
`names` as a Python dict's text, "{0: 'Text', 1: 'Icon'}") or from a data.yaml (`names` as a list or
as a dict of index to name). None when the model carries none."""

from __future__ import annotations

import ast
from pathlib import Path
from typing import Any

from ...errors import PluginError

WHO = "detector 'yolov5'"


def names_in_metadata(metadata: dict[str, str], model: Path) -> list[str] | None:
    """The `names` of the model's metadata_props, None when there is no such entry."""
    text = metadata.get("names")
    if text is None:
        return None
    try:
        value = ast.literal_eval(text)
    except (ValueError, SyntaxError):
        raise PluginError(
            f"{WHO}: the metadata 'names' of {model} is not a Python dict or list of class names "
            f"(as ultralytics writes it, e.g. \"{{0: 'Text', 1: 'Icon'}}\"): {text[:80]!r}; give the names "
            "with detector.classes=data.yaml"
        ) from None
    return _listed(value, f"the metadata 'names' of {model}")


def names_in_yaml(path: Path) -> list[str]:
    """`names` of a data.yaml (a list, or a dict from 0..n-1 to names); `nc`, when given, must agree."""
    import yaml

    if not path.is_file():
        raise PluginError(f"{WHO}: no class-names file at {path} (detector.classes: a data.yaml with `names`)")
    try:
        data = yaml.safe_load(path.read_text())
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise PluginError(f"{WHO}: {path} is not YAML: {str(exc).splitlines()[0]}") from None
    if not isinstance(data, dict) or "names" not in data:
        raise PluginError(
            f"{WHO}: {path} holds no `names`; expected a data.yaml such as `names: [Text, Icon, Image]` "
            "or `names: {0: Text, 1: Icon}`"
        )
    names = _listed(data["names"], f"`names` in {path}")
    count = data.get("nc")
    if count is not None and count != len(names):
        raise PluginError(f"{WHO}: {path} says nc: {count} but lists {len(names)} names")
    return names


def _listed(value: Any, where: str) -> list[str]:
    if isinstance(value, dict):
        try:
            indices = sorted(int(k) for k in value)
        except (TypeError, ValueError):
            raise PluginError(
                f"{WHO}: {where} maps {list(value)[:3]}...; expected class indices 0, 1, 2, ..."
            ) from None
        if indices != list(range(len(indices))):
            raise PluginError(f"{WHO}: {where} numbers its classes {indices[:12]}; expected 0 to {len(indices) - 1}")
        by_index = {int(k): v for k, v in value.items()}
        value = [by_index[i] for i in indices]
    if not isinstance(value, (list, tuple)) or not value or not all(isinstance(n, str) and n.strip() for n in value):
        raise PluginError(f"{WHO}: {where} is not a list of class names (text), got {str(value)[:80]}")
    return [n.strip() for n in value]
