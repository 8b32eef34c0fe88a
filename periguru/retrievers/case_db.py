"""The case database: solved tasks (instruction, app, steps in words), from YAML files.

cases:
  - app: settings
    instruction: Turn on Bluetooth
    steps: ['Tap "Settings"', 'Tap "Bluetooth"', Finish]
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import yaml

from ..errors import PeriguruError
from .case_steps import parse_case_step

BUILT_IN = "cases.yaml"


@dataclass(frozen=True)
class Case:
    instruction: str
    app: str
    steps: tuple[str, ...]
    id: str = ""


def built_in_path() -> Path:
    return Path(str(resources.files("periguru.retrievers") / BUILT_IN))


def _case(entry, where: str) -> Case:
    if not isinstance(entry, dict) or not entry.get("instruction") or not entry.get("steps"):
        raise PeriguruError(f"{where}: a case needs `instruction` and a list of `steps`, got {entry!r}")
    steps = entry["steps"]
    if not isinstance(steps, list):
        raise PeriguruError(f"{where}: `steps` must be a list of steps such as 'Tap \"Settings\"'")
    for number, step in enumerate(steps, 1):
        try:
            parse_case_step(str(step))
        except PeriguruError as error:
            raise PeriguruError(f"{where}, step {number}: {error}") from None
    return Case(
        str(entry["instruction"]).strip(),
        str(entry.get("app", "")),
        tuple(str(s) for s in steps),
        str(entry.get("id", "")),
    )


def load_cases(path: str | Path) -> list[Case]:
    path = Path(path).expanduser()
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise PeriguruError(
            f"the case database {path} does not exist; give retriever.cases=PATH to a YAML "
            f"file with a `cases:` list, or leave it empty for the built-in one"
        ) from None
    except yaml.YAMLError as error:
        raise PeriguruError(f"the case database {path} is not valid YAML: {error}") from None
    entries = data.get("cases") if isinstance(data, dict) else data
    if not isinstance(entries, list) or not entries:
        raise PeriguruError(f"the case database {path} holds no `cases:` list")
    return [_case(entry, f"{path}, case {i}") for i, entry in enumerate(entries, 1)]
