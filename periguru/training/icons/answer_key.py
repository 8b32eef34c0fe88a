"""A held-out family's answer key (answer_keys/<family>.yaml): for each of its glyphs, the labeller's
glyphs that are right for it; an empty set means "no label" is the only right answer."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from ...errors import PeriguruError
from .families import FamilyGlyph, base_name

KEYS = Path(__file__).parent / "answer_keys"


@dataclass(frozen=True)
class AnswerKey:
    family: str
    right: dict[str, frozenset[str]]  # "name" (any style) or "style/name" -> Material glyph names

    def accepted(self, glyph: FamilyGlyph) -> frozenset[str]:
        return self.right.get(glyph.name) or self.right.get(base_name(glyph)) or frozenset()


def answer_key(family: str, known: set[str] | None = None) -> AnswerKey:
    """The family's key; with `known` (the labeller's glyph names), every right label must be one."""
    path = KEYS / f"{family}.yaml"
    if not path.is_file():
        raise PeriguruError(f"no answer key for the icon family {family!r} at {path}")
    raw = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    if not isinstance(raw, dict) or not all(isinstance(v, list) and v for v in raw.values()):
        raise PeriguruError(f"{path}: each entry must map a glyph name to a non-empty list of label glyphs")
    right = {str(name): frozenset(map(str, labels)) for name, labels in raw.items()}
    unknown = sorted({label for labels in right.values() for label in labels} - (known or set())) if known else []
    if unknown:
        raise PeriguruError(f"{path} names glyphs the labeller does not know: {', '.join(unknown)}")
    return AnswerKey(family, right)
