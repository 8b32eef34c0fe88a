"""YAML that remembers where each mapping, list and key came from, for error messages."""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from ..errors import SpecError


class _Loader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 booleans: only true/false, so `on`, `off`, `yes`, `no` stay words."""


_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)


class SpecMap(dict):
    """A YAML mapping with `file`, `line` and the line of each key in `key_lines`."""

    file: str = ""
    line: int = 0

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.key_lines: dict = {}

    def line_of(self, key) -> int:
        return self.key_lines.get(key, self.line)


class SpecList(list):
    """A YAML sequence with `file`, `line` and the line of each item in `item_lines`."""

    file: str = ""
    line: int = 0

    def __init__(self, *args):
        super().__init__(*args)
        self.item_lines: list[int] = []

    def line_of(self, index: int) -> int:
        return self.item_lines[index] if 0 <= index < len(self.item_lines) else self.line


MAX_VALUES = 200_000  # values in one file once aliases are expanded (a "billion laughs" stops here)
MAX_DEPTH = 100  # mappings and lists nested in each other
_MERGE = "tag:yaml.org,2002:merge"


class _Budget:
    def __init__(self, file: str):
        self.file, self.left = file, MAX_VALUES

    def spend(self, node, depth: int) -> None:
        self.left -= 1
        line = node.start_mark.line + 1
        if self.left < 0:
            raise SpecError(
                f"more than {MAX_VALUES} values once its aliases (*name) are expanded: "
                f"an alias bomb? write the values out, or use fewer aliases",
                self.file,
                line,
            )
        if depth > MAX_DEPTH:
            raise SpecError(f"mappings and lists nested more than {MAX_DEPTH} deep", self.file, line)


def _merged(node, loader, file: str, budget: _Budget, depth: int) -> list:
    """The (key node, converted value, line) pairs a merge key (`<<: *base`) brings in."""
    sources = node.value if isinstance(node, yaml.SequenceNode) else [node]
    pairs = []
    for source in sources:
        if not isinstance(source, yaml.MappingNode):
            raise SpecError("a merge key (<<) takes a mapping or a list of mappings", file, source.start_mark.line + 1)
        converted = _convert(source, loader, file, budget, depth + 1)
        pairs.extend((key, value, converted.line_of(key)) for key, value in converted.items())
    return pairs


def _convert(node, loader, file: str, budget: _Budget, depth: int = 0):
    budget.spend(node, depth)
    if isinstance(node, yaml.MappingNode):
        result = SpecMap()
        result.file, result.line = file, node.start_mark.line + 1
        merged: list = []
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE:
                merged.extend(_merged(value_node, loader, file, budget, depth))
                continue
            key = loader.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if not isinstance(key, (str, int, float, bool)):
                raise SpecError("a mapping key must be a plain word or number", file, line)
            if key in result:
                raise SpecError(f"duplicate key {key!r}", file, line)
            result[key] = _convert(value_node, loader, file, budget, depth + 1)
            result.key_lines[key] = line
        for key, value, line in merged:  # keys written out win over merged ones, earlier merges over later
            if key not in result:
                result[key] = value
                result.key_lines[key] = line
        return result
    if isinstance(node, yaml.SequenceNode):
        result = SpecList()
        result.file, result.line = file, node.start_mark.line + 1
        for item in node.value:
            result.append(_convert(item, loader, file, budget, depth + 1))
            result.item_lines.append(item.start_mark.line + 1)
        return result
    return loader.construct_object(node, deep=True)


def parse_yaml(text: str, file: str = "<string>"):
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        return None if node is None else _convert(node, loader, file, _Budget(file))
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else 0
        raise SpecError(f"not valid YAML: {exc.problem or exc}", file, line) from None
    except yaml.YAMLError as exc:
        raise SpecError(f"not valid YAML: {exc}", file) from None
    except RecursionError:
        line = loader.get_mark().line + 1  # where the reader stopped
        raise SpecError(f"nested too deeply to read (at most {MAX_DEPTH} levels)", file, line) from None
    finally:
        loader.dispose()


def load_yaml(path) -> object:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(f"cannot read the file: {exc.strerror}", str(path)) from None
    return parse_yaml(text, str(path))
