"""Read and check an app file: every key known, every name declared, every reference resolvable.

Errors are `SpecError`s that name the file and line (from the YAML node marks).
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

from ..errors import SpecError
from ..render.icons import icon_char
from .expressions import Template, compile_expr, compile_template
from .model import AppSpec, Const, Effect, Screen, Widget
from .yaml_loader import SpecList, SpecMap, load_yaml, parse_yaml

DOMAINS = ("news", "social", "shopping", "learning", "other")
TEXT_STYLES = ("body", "body_small", "headline", "title", "subtitle", "caption", "label", "overline")
COLORS = ("default", "muted", "primary", "error")
COMMON = {
    "type": "str",
    "id": "str",
    "desc": "tpl",
    "visible": "expr",
    "on_tap": "effects",
    "on_long_press": "effects",
    "flex": "num",
}

ITEM = {
    "image": "tpl",
    "avatar": "tpl",
    "icon": "icon",
    "title": "tpl",
    "subtitle": "tpl",
    "meta": "tpl",
    "badge": "tpl",
    "trailing": "icon_button",
}
GRID_ITEM = {k: v for k, v in ITEM.items() if k not in ("avatar", "meta")}
WIDGETS = {
    "text": {
        "text": "tpl!",
        "style": TEXT_STYLES,
        "color": COLORS,
        "align": ("left", "center", "right"),
        "max_lines": "int",
        "bold": "bool",
    },
    "image": {"image": "tpl!", "height": "num", "width": "num", "shape": ("rect", "rounded", "circle")},
    "icon": {"icon": "icon!", "size": "num", "color": COLORS},
    "text_button": {"label": "tpl!", "icon": "icon", "enabled": "expr"},
    "button": {
        "label": "tpl!",
        "icon": "icon",
        "style": ("filled", "outlined", "tonal", "danger"),
        "full_width": "bool",
        "enabled": "expr",
    },
    "text_field": {
        "var": "var!",
        "hint": "tpl",
        "icon": "icon",
        "style": ("outlined", "filled", "search"),
        "password": "bool",
        "on_submit": "effects",
        "multiline": "bool",
    },
    "checkbox": {"label": "tpl", "var": "var", "checked": "expr"},
    "switch": {"label": "tpl", "var": "var", "checked": "expr"},
    "row": {
        "children": "widgets!",
        "align": ("center", "top"),
        "spacing": "num",
        "justify": ("start", "between", "end"),
    },
    "column": {"children": "widgets!", "spacing": "num"},
    "card": {"children": "widgets!"},
    "list": {
        "items": "expr!",
        "filter": "expr",
        "limit": "int",
        "style": ("plain", "media", "card"),
        "orientation": ("vertical", "horizontal"),
        "divider": "bool",
        "empty": "tpl",
        "item": ITEM,
    },
    "grid": {"items": "expr!", "filter": "expr", "limit": "int", "columns": "int", "empty": "tpl", "item": GRID_ITEM},
    "chips": {"var": "var", "items": ("list", {"label": "tpl!", "value": "any!"})},
    "carousel": {
        "items": "expr",
        "pages": ("list", {"image": "tpl!", "title": "tpl"}),
        "item": {"image": "tpl", "title": "tpl"},
        "var": "var",
        "height": "num",
    },
    "page_indicator": {"count": "expr!", "var": "var!"},
    "divider": {},
    "spacer": {"height": "num"},
}
ICON_BUTTON = {"icon": "icon!", "desc": "tpl", "on_tap": "effects", "badge": "tpl", "visible": "expr", "id": "str"}
TOOLBAR = {
    "title": "tpl",
    "subtitle": "tpl",
    "style": ("small", "center", "large"),
    "nav": "nav",
    "actions": ("list", ICON_BUTTON),
}
TABS = {"var": "var!", "items": ("list!", {"label": "tpl!", "value": "any!", "on_tap": "effects"}), "on_tap": "effects"}
BOTTOM_NAV = {
    "var": "var",
    "items": (
        "list!",
        {"icon": "icon!", "label": "tpl!", "value": "any", "screen": "screen", "on_tap": "effects", "badge": "tpl"},
    ),
}
FAB = {"icon": "icon!", "label": "tpl", "desc": "tpl", "on_tap": "effects"}
DRAWER = {
    "header": {"title": "tpl", "subtitle": "tpl", "avatar": "tpl", "image": "tpl"},
    "items": ("list!", {"icon": "icon", "label": "tpl!", "on_tap": "effects", "selected": "expr", "id": "str"}),
}
MODAL = {
    "style": ("dialog", "sheet", "menu"),
    "title": "tpl",
    "text": "tpl",
    "body": "widgets",
    "options": ("list", {"icon": "icon", "label": "tpl!", "on_tap": "effects", "id": "str"}),
    "buttons": ("list", {"label": "tpl!", "style": ("text", "filled", "danger"), "on_tap": "effects", "id": "str"}),
    "dismissable": "bool",
}
SCREEN = {
    "title": "str",
    "toolbar": TOOLBAR,
    "tabs": TABS,
    "body": "widgets",
    "bottom_nav": BOTTOM_NAV,
    "fab": FAB,
    "drawer": DRAWER,
    "modals": "modals",
    "background": "tpl",
}
APP = {
    "id": "str!",
    "name": "str!",
    "domain": DOMAINS,
    "package": "str",
    "color": "str",
    "start": "screen!",
    "data": "any",
    "state": "any",
    "modals": "modals",
    "screens": "any!",
    "description": "str",
}

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


class _Context:
    def __init__(self, file: str, known: frozenset, state_vars: frozenset):
        self.file, self.known, self.state_vars = file, known, state_vars
        self.screen_refs: list[tuple[str, int]] = []
        self.modal_refs: list[tuple[str, int]] = []

    def fail(self, message: str, line: int):
        raise SpecError(message, self.file, line)


def _line(container, key, fallback: int = 0) -> int:
    if isinstance(container, (SpecMap, SpecList)):
        return container.line_of(key)
    return fallback


def _dict_expression(source: str) -> bool:
    """Whether a string with braces is an expression whose braces are all record (dict) literals."""
    try:
        tree = ast.parse(source.strip(), mode="eval")
    except SyntaxError:
        return False
    nodes = list(ast.walk(tree))
    return any(isinstance(n, ast.Dict) for n in nodes) and not any(isinstance(n, ast.Set) for n in nodes)


def compile_value(raw, file: str, line: int, known: frozenset):
    """An effect's value (docs/app-spec.md, "Effects"): a plain YAML value as is; a string is an
    expression, or a template when it has `{expr}` parts (braces that are not record literals)."""
    if not isinstance(raw, str):
        return Const(raw)
    if "{" in raw and not _dict_expression(raw):
        return compile_template(raw, file, line, known)
    try:
        return compile_expr(raw, file, line, known)
    except SpecError as exc:
        if "{" not in raw and ("unknown name" in exc.reason or "not a valid expression" in exc.reason):
            raise SpecError(
                f"{exc.reason} (a text value needs quotes inside the YAML string, "
                f'e.g. "\'{raw}\'", or braces, e.g. "{{item.id}}")',
                file,
                line,
            ) from None
        raise


def _value(raw, ctx: _Context, line: int):
    return compile_value(raw, ctx.file, line, ctx.known)


def _var(name, ctx: _Context, line: int) -> str:
    if not isinstance(name, str) or name not in ctx.state_vars:
        declared = ", ".join(sorted(ctx.state_vars)) or "none"
        ctx.fail(f"{name!r} is not a state variable (declare it under `state:`; declared: {declared})", line)
    return name


def _effects(raw, ctx: _Context, line: int) -> list[Effect]:
    if raw is None:
        return []
    if not isinstance(raw, list):
        raw = [raw]
    effects = []
    for index, item in enumerate(raw):
        at = _line(raw, index, line)
        effects.append(_effect(item, ctx, at))
    return effects


def _effect(item, ctx: _Context, line: int) -> Effect:
    if isinstance(item, str):
        if item in ("back", "home", "close"):
            return Effect(item, None, ctx.file, line)
        ctx.fail(
            f"unknown effect {item!r}: a bare word effect is back, home or close; others are "
            f"mappings such as {{go: screen}} or {{set: {{var: value}}}}",
            line,
        )
    if not isinstance(item, dict) or not item:
        ctx.fail("an effect is a word (back, home, close) or a one-key mapping such as {go: screen}", line)
    if "if" in item:
        extra = set(item) - {"if", "then", "else"}
        if extra:
            ctx.fail(f"an `if` effect takes only if, then and else (not {', '.join(sorted(extra))})", line)
        return Effect(
            "if",
            (
                compile_expr(item["if"], ctx.file, line, ctx.known),
                _effects(item.get("then"), ctx, line),
                _effects(item.get("else"), ctx, line),
            ),
            ctx.file,
            line,
        )
    if len(item) != 1:
        ctx.fail(f"an effect has exactly one key, got {', '.join(map(str, item))} (write a list of effects)", line)
    ((kind, arg),) = item.items()
    if kind in ("go", "replace"):
        if not isinstance(arg, str):
            ctx.fail(f"{kind} takes a screen name", line)
        ctx.screen_refs.append((arg, line))
        return Effect(kind, arg, ctx.file, line)
    if kind == "open":
        if not isinstance(arg, str):
            ctx.fail("open takes a modal name", line)
        ctx.modal_refs.append((arg, line))
        return Effect(kind, arg, ctx.file, line)
    if kind == "drawer":
        if arg not in ("open", "close"):
            ctx.fail("drawer takes open or close", line)
        return Effect(kind, arg, ctx.file, line)
    if kind == "toast":
        return Effect(kind, compile_template(arg, ctx.file, line, ctx.known), ctx.file, line)
    if kind == "toggle":
        return Effect(kind, _var(arg, ctx, line), ctx.file, line)
    if kind in ("set", "increment", "append", "remove", "toggle_in"):
        if not isinstance(arg, dict) or not arg:
            ctx.fail(f"{kind} takes a mapping of state variables to values, e.g. {{{kind}: {{name: value}}}}", line)
        return Effect(
            kind,
            {_var(k, ctx, _line(arg, k, line)): _value(v, ctx, _line(arg, k, line)) for k, v in arg.items()},
            ctx.file,
            line,
        )
    if kind == "update":
        if not isinstance(arg, dict) or set(arg) != {"var", "where", "set"}:
            ctx.fail("update takes {var: list_variable, where: expression, set: {field: value}}", line)
        if not isinstance(arg["set"], dict):
            ctx.fail("update's set is a mapping of record fields to values", line)
        known = ctx.known | {"row"}
        inner = _Context(ctx.file, known, ctx.state_vars)
        return Effect(
            kind,
            (
                _var(arg["var"], ctx, line),
                compile_expr(arg["where"], ctx.file, line, known),
                {k: _value(v, inner, line) for k, v in arg["set"].items()},
            ),
            ctx.file,
            line,
        )
    ctx.fail(
        f"unknown effect {kind!r}; effects: go, replace, back, home, set, toggle, increment, append, "
        f"remove, toggle_in, update, open, close, drawer, toast, if",
        line,
    )


def _icon(raw, ctx: _Context, line: int) -> Template:
    template = compile_template(raw, ctx.file, line, ctx.known)
    if template.is_constant and raw:
        try:
            icon_char(str(raw))
        except Exception as exc:
            ctx.fail(str(exc), line)
    return template


def _convert(kind, raw, ctx: _Context, line: int, path: str):
    """Turn one YAML value into its compiled form according to `kind` (see the tables above)."""
    if isinstance(kind, dict):
        return _record(raw, kind, ctx, line, path)
    if isinstance(kind, tuple) and kind and kind[0] in ("list", "list!"):
        if not isinstance(raw, list):
            ctx.fail("expected a list", line)
        return [_record(item, kind[1], ctx, _line(raw, i, line), f"{path}/{i}") for i, item in enumerate(raw)]
    if isinstance(kind, tuple):
        if raw not in kind:
            ctx.fail(f"expected one of {', '.join(kind)}, got {raw!r}", line)
        return raw
    kind = kind.rstrip("!")
    if kind == "tpl":
        return compile_template(raw, ctx.file, line, ctx.known)
    if kind == "expr":
        return compile_expr(raw, ctx.file, line, ctx.known)
    if kind == "effects":
        return _effects(raw, ctx, line)
    if kind == "icon":
        return _icon(raw, ctx, line)
    if kind == "var":
        return _var(raw, ctx, line)
    if kind == "screen":
        if not isinstance(raw, str):
            ctx.fail("expected a screen name", line)
        ctx.screen_refs.append((raw, line))
        return raw
    if kind == "str":
        if not isinstance(raw, (str, int, float)) or isinstance(raw, bool):
            ctx.fail(f"expected a word or text, got {type(raw).__name__}", line)
        return str(raw)
    if kind == "int":
        if not isinstance(raw, int) or isinstance(raw, bool):
            ctx.fail(f"expected a whole number, got {raw!r}", line)
        return raw
    if kind == "num":
        if not isinstance(raw, (int, float)) or isinstance(raw, bool) or raw < 0:
            ctx.fail(f"expected a non-negative number, got {raw!r}", line)
        return float(raw)
    if kind == "bool":
        if not isinstance(raw, bool):
            ctx.fail(f"expected true or false, got {raw!r}", line)
        return raw
    if kind == "any":
        return raw
    if kind == "widgets":
        return _widgets(raw, ctx, line, path)
    if kind == "nav":
        if raw in ("back", "menu", "none"):
            return raw
        return _record(raw, ICON_BUTTON, ctx, line, path)
    if kind == "icon_button":
        return _record(raw, ICON_BUTTON, ctx, line, path)
    if kind == "modals":
        return _modals(raw, ctx, line, path)
    raise AssertionError(f"unknown schema kind {kind}")


def _record(raw, schema: dict, ctx: _Context, line: int, path: str) -> dict:
    if not isinstance(raw, dict):
        ctx.fail(f"expected a mapping with keys {', '.join(schema)}", line)
    line = getattr(raw, "line", line)
    unknown = [k for k in raw if k not in schema]
    if unknown:
        ctx.fail(f"unknown key {unknown[0]!r}; allowed here: {', '.join(schema)}", _line(raw, unknown[0], line))
    out = {}
    for key, kind in schema.items():
        required = (isinstance(kind, str) and kind.endswith("!")) or (
            isinstance(kind, tuple) and kind and kind[0] == "list!"
        )
        if key not in raw:
            if required:
                ctx.fail(f"missing key {key!r}", line)
            continue
        out[key] = _convert(kind, raw[key], ctx, _line(raw, key, line), f"{path}/{key}")
    out["_line"] = line
    return out


def _widgets(raw, ctx: _Context, line: int, path: str) -> list[Widget]:
    if raw is None:
        return []
    if not isinstance(raw, list):
        ctx.fail("expected a list of widgets (each a mapping with a type)", line)
    return [_widget(item, ctx, _line(raw, i, line), f"{path}/{i}") for i, item in enumerate(raw)]


def _widget(raw, ctx: _Context, line: int, path: str) -> Widget:
    if not isinstance(raw, dict) or "type" not in raw:
        ctx.fail(f"a widget is a mapping with a type (one of {', '.join(WIDGETS)})", line)
    line = getattr(raw, "line", line)
    kind = raw["type"]
    if kind not in WIDGETS:
        ctx.fail(f"unknown widget type {kind!r}; types: {', '.join(WIDGETS)}", _line(raw, "type", line))
    props = _record(raw, {**COMMON, **WIDGETS[kind]}, ctx, line, path)
    children = props.pop("children", [])
    if kind in ("checkbox", "switch") and "var" not in props and "checked" not in props:
        ctx.fail(f"a {kind} needs a var (a boolean state variable) or checked + on_tap", line)
    if kind == "carousel" and ("items" in props) == ("pages" in props):
        ctx.fail("a carousel needs either items (with item) or pages", line)
    return Widget(kind, props, path, ctx.file, line, children)


def _modals(raw, ctx: _Context, line: int, path: str) -> dict:
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        ctx.fail("modals is a mapping from a modal name to its spec", line)
    return {name: _record(spec, MODAL, ctx, _line(raw, name, line), f"{path}/{name}") for name, spec in raw.items()}


def _names(raw, what: str, ctx: _Context, line: int) -> None:
    for name in raw:
        if not isinstance(name, str) or not _NAME.match(name):
            ctx.fail(f"{what} name {name!r} must be a word (letters, digits, _)", _line(raw, name, line))


def build_app(raw, file: str) -> AppSpec:
    if not isinstance(raw, dict):
        raise SpecError("an app file is a mapping with id, name, start and screens", file, 1)
    data, state = raw.get("data") or {}, raw.get("state") or {}
    pre = _Context(file, frozenset(), frozenset())
    for key, value in (("data", data), ("state", state)):
        if not isinstance(value, dict):
            pre.fail(f"{key} must be a mapping of names to values", _line(raw, key, 1))
        _names(value, f"a {key}", pre, _line(raw, key, 1))
    both = set(data) & set(state)
    if both:
        pre.fail(f"{sorted(both)[0]!r} is both data and state", _line(raw, "state", 1))
    ctx = _Context(file, frozenset(data) | frozenset(state), frozenset(state))
    top = _record(raw, APP, ctx, getattr(raw, "line", 1), "")
    screens_raw = raw["screens"]
    if not isinstance(screens_raw, dict) or not screens_raw:
        ctx.fail("screens must map screen names to screens", _line(raw, "screens", 1))
    _names(screens_raw, "a screen", ctx, _line(raw, "screens", 1))
    screens = {}
    for name, body in screens_raw.items():
        at = _line(screens_raw, name, 1)
        props = _record(body if body is not None else SpecMap(), SCREEN, ctx, at, name)
        screens[name] = Screen(name, props, props.pop("body", []), props.pop("modals", {}), file, at)
    app_id = top["id"]
    stem = Path(file).stem
    if file.endswith((".yaml", ".yml")) and app_id != stem:
        ctx.fail(f"the app id {app_id!r} must equal the file name {stem!r}", _line(raw, "id", 1))
    spec = AppSpec(
        id=app_id,
        name=top["name"],
        domain=top.get("domain", "other"),
        package=top.get("package") or f"com.periguru.{app_id.replace('-', '_')}",
        color=top.get("color"),
        start=top["start"],
        data=dict(data),
        state=dict(state),
        modals=top.get("modals", {}),
        screens=screens,
        file=file,
        description=top.get("description", ""),
    )
    if spec.color:
        from ..render.themes import hex_rgb

        try:
            hex_rgb(spec.color)
        except ValueError:
            ctx.fail(f"color {spec.color!r} is not a #RRGGBB colour", _line(raw, "color", 1))
    all_modals = set(spec.modals) | {m for s in screens.values() for m in s.modals}
    for name, line in ctx.screen_refs:
        if name not in screens:
            ctx.fail(f"unknown screen {name!r}; screens: {', '.join(screens)}", line)
    for name, line in ctx.modal_refs:
        if name not in all_modals:
            ctx.fail(f"unknown modal {name!r}; modals: {', '.join(sorted(all_modals)) or 'none'}", line)
    return spec


def load_app_file(path) -> AppSpec:
    raw = load_yaml(path)
    return build_app(raw, str(path))


def load_app_text(text: str, file: str = "<app>") -> AppSpec:
    return build_app(parse_yaml(text, file), file)
