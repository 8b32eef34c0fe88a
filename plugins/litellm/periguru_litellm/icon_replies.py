"""A multimodal model's answer for a sheet of numbered icons, read into {number: label}: a JSON
object ({"1": "search", "2": "unknown"}), possibly inside a code fence or after some prose, or lines
"1: search". "unknown" and its kin mean: leave that icon unlabelled."""

from __future__ import annotations

import json
import re

UNSURE = {"", "unknown", "unsure", "none", "n/a", "na", "?", "null", "not sure", "no icon", "nothing", "unclear"}
MAX_LABEL = 40  # characters: a label is a few words, not a sentence
_OBJECT = re.compile(r"\{.*\}", re.DOTALL)
_LINE = re.compile(r"^\s*[#(\[]?(\d+)[)\].:\-=\s]\s*[\"']?([^\"'\n]*?)[\"',]?\s*$", re.MULTILINE)


def clean_label(value) -> str:
    """A label as the screen document shows it (lower case, single spaces), "" when unsure."""
    if not isinstance(value, str):
        return ""
    label = " ".join(value.replace("_", " ").split()).strip(" .").lower()
    return "" if label in UNSURE or len(label) > MAX_LABEL else label


def parse_icon_labels(text: str, count: int) -> dict[int, str] | None:
    """{number: label ("" when unsure)} for the numbers 1..count the reply names; None when the
    reply names none of them (it did not parse)."""
    found: dict[int, str] = {}
    match = _OBJECT.search(text or "")
    if match:
        try:
            raw = json.loads(match.group(0))
        except ValueError:
            raw = None
        if isinstance(raw, dict):
            for key, value in raw.items():
                if str(key).strip().isdigit() and 1 <= int(key) <= count:
                    found[int(key)] = clean_label(value)
    if not found:
        for number, label in _LINE.findall(text or ""):
            if 1 <= int(number) <= count:
                found[int(number)] = clean_label(label)
    return found or None
