"""Selectors: how a reference solution step names a ground-truth node (docs/app-spec.md)."""

from __future__ import annotations

from ..errors import SpecError
from ..runtime.node import Node

KEYS = ("text", "text_contains", "desc", "id", "vins", "list", "index", "has_text", "within", "clickable", "nth")


def _norm(text) -> str:
    return " ".join(str(text or "").split()).casefold()


def check_selector(raw, file: str = "", line: int = 0) -> dict:
    if not isinstance(raw, dict) or not raw:
        raise SpecError(f"a selector is a mapping with some of {', '.join(KEYS)}", file, line)
    line = getattr(raw, "line", line)
    unknown = [k for k in raw if k not in KEYS]
    if unknown:
        raise SpecError(f"unknown selector key {unknown[0]!r}; keys: {', '.join(KEYS)}", file, line)
    if "index" in raw and "list" not in raw:
        raise SpecError("index needs list: {list: articles, index: 2}", file, line)
    for key in ("index", "nth"):
        if key in raw and (not isinstance(raw[key], int) or isinstance(raw[key], bool) or raw[key] < 0):
            raise SpecError(f"{key} must be a whole number from 0", file, line)
    if "clickable" in raw and not isinstance(raw["clickable"], bool):
        raise SpecError("clickable must be true or false", file, line)
    out = dict(raw.items())
    if "within" in raw:
        out["within"] = check_selector(raw["within"], file, line)
    for key in ("text", "text_contains", "desc", "id", "vins", "list", "has_text"):
        if key in out and not isinstance(out[key], (str, int, float)):
            raise SpecError(f"{key} must be a text", file, line)
    return out


def _matches(node: Node, sel: dict) -> bool:
    if "text" in sel and _norm(node.text) != _norm(sel["text"]):
        return False
    if "text_contains" in sel and _norm(sel["text_contains"]) not in _norm(node.text):
        return False
    if "desc" in sel and _norm(node.content_desc) != _norm(sel["desc"]):
        return False
    if "id" in sel and node.short_id != str(sel["id"]):
        return False
    if "vins" in sel and node.vins != sel["vins"]:
        return False
    if "list" in sel and (node.vins != "ListItem" or node.list_id != str(sel["list"])):
        return False
    if "index" in sel and node.index != sel["index"]:
        return False
    if "clickable" in sel and node.clickable != sel["clickable"]:
        return False
    return "has_text" not in sel or any(_norm(n.text) == _norm(sel["has_text"]) for n in node.walk())


def select_all(roots: list[Node], sel: dict) -> list[Node]:
    """Every match, the topmost layer first (pop-up, drawer, keyboard ... then the screen)."""
    scopes = [list(reversed(roots))]
    if "within" in sel:
        parent = select(roots, sel["within"])
        if parent is None:
            return []
        scopes = [parent.children]
    found = []
    for scope in scopes:
        for root in scope:
            for node in root.walk():
                if _matches(node, sel):
                    found.append(node)
    return found


def select(roots: list[Node], sel: dict) -> Node | None:
    found = select_all(roots, sel)
    nth = sel.get("nth", 0)
    return found[nth] if nth < len(found) else None


def describe(sel: dict) -> str:
    return "{" + ", ".join(f"{k}: {describe(v) if isinstance(v, dict) else repr(v)}" for k, v in sel.items()) + "}"
