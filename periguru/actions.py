"""The action language: what the LLM may ask for, one printer and one forgiving parser.

    Tap(5)  Tap(x=540, y=1200)  Tap(12, "top-left")  Long_press(5)  Text("hello")
    Scroll("down")  Scroll("down", 3)  Back()  Finish()

A target is an element id, a point in screenshot pixels, or a grid cell with a sub-area (the
AppAgent baseline); the grid formatter turns cells into points before anything is touched.
`Scroll("down")` moves the view towards what lies below, as a finger swiping up does.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from typing import Any

from .geometry import Point

DIRECTIONS = ("up", "down", "left", "right")
GRID_AREAS = ("center", "top-left", "top", "top-right", "left", "right", "bottom-left", "bottom", "bottom-right")


@dataclass(frozen=True)
class Cell:
    """A grid cell (numbered from 1) and one of its nine sub-areas."""

    index: int
    area: str = "center"


Target = int | Point | Cell


@dataclass(frozen=True)
class Tap:
    target: Target


@dataclass(frozen=True)
class LongPress:
    target: Target


@dataclass(frozen=True)
class Text:
    text: str


@dataclass(frozen=True)
class Scroll:
    direction: str
    target: int | None = None


@dataclass(frozen=True)
class Back:
    pass


@dataclass(frozen=True)
class Finish:
    pass


Action = Tap | LongPress | Text | Scroll | Back | Finish

FUNCTION_HELP = 'Tap(id), Long_press(id), Text("words to type"), Scroll("up"|"down"|"left"|"right"), Back() or Finish()'


class ActionParseError(ValueError):
    """The reply holds no well-formed action; the message is written to be fed back to the LLM.
    `reason` (periguru.episode.REASONS) is "unusable_reply", or "bad_target" for a target no screen
    can have (an id of more than MAX_ID_DIGITS digits)."""

    def __init__(self, message: str, reason: str = "unusable_reply"):
        super().__init__(message)
        self.reason = reason


# ---------------------------------------------------------------- printing


def _number(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else repr(float(value))


def _target(target: Target) -> str:
    if isinstance(target, bool):
        raise TypeError("a target cannot be a bool")
    if isinstance(target, int):
        return str(target)
    if isinstance(target, Point):
        return f"x={_number(target.x)}, y={_number(target.y)}"
    if isinstance(target, Cell):
        return f"{target.index}, {json.dumps(target.area)}"
    raise TypeError(f"not a target: {target!r}")


def format_action(action: Action) -> str:
    if isinstance(action, Tap):
        return f"Tap({_target(action.target)})"
    if isinstance(action, LongPress):
        return f"Long_press({_target(action.target)})"
    if isinstance(action, Text):
        return f"Text({json.dumps(action.text, ensure_ascii=False)})"
    if isinstance(action, Scroll):
        extra = "" if action.target is None else f", {action.target}"
        return f"Scroll({json.dumps(action.direction)}{extra})"
    if isinstance(action, Back):
        return "Back()"
    if isinstance(action, Finish):
        return "Finish()"
    raise TypeError(f"not an action: {action!r}")


# ---------------------------------------------------------------- JSON


def action_to_dict(action: Action) -> dict[str, str]:
    return {"call": format_action(action)}


def action_from_dict(data: dict[str, Any]) -> Action:
    return parse_action(data["call"])


# ---------------------------------------------------------------- parsing

_NAMES = {
    "tap": "tap",
    "click": "tap",
    "press": "tap",
    "touch": "tap",
    "long_press": "long",
    "longpress": "long",
    "long_tap": "long",
    "long_click": "long",
    "text": "text",
    "type": "text",
    "input": "text",
    "type_text": "text",
    "input_text": "text",
    "scroll": "scroll",
    "swipe": "scroll",
    "back": "back",
    "go_back": "back",
    "press_back": "back",
    "finish": "finish",
    "done": "finish",
    "stop": "finish",
    "end": "finish",
    "complete": "finish",
}
_CALL = re.compile(r"(?<![\w.])(" + "|".join(sorted(_NAMES, key=len, reverse=True)) + r")\s*\(", re.IGNORECASE)
_FUNCTION_LABEL = re.compile(r"^[ \t>*#_-]*(?:function(?:\s+call)?|call)[ \t*_]*:", re.IGNORECASE | re.MULTILINE)
_BARE = re.compile(r"^[ \t`*_>\"'-]*(finish|done|back)[ \t`*_.!\"'()]*$", re.IGNORECASE | re.MULTILINE)
_QUOTES = {'"': '"', "'": "'", "“": "”", "‘": "’", "`": "`"}
_TARGET_KEYS = {"id", "element", "element_id", "elementid", "target", "index", "idx", "widget", "n"}
_TEXT_KEYS = {"text", "input", "content", "value", "string", "s", "input_str", "msg"}
_DIRECTION_KEYS = {"direction", "dir", "to", "towards"}
_AREA_KEYS = {"subarea", "sub_area", "region", "position"}
_CELL_KEYS = {"cell", "grid", "area", "area_index", "grid_cell"}


# Every scan below is one pass over the reply (linear in its length, no backtracking regex);
# tests/hardening checks that the parse time grows linearly.
MAX_REPLY_CHARS = 200_000  # a longer reply is refused (unusable_reply) instead of read
MAX_ID_DIGITS = 9  # an id or cell number longer than this cannot be on any screen: bad_target
_VALUE_STARTS = "([{,=:"  # a quote opens a string only where a value begins: "I'm" is not a string
_FENCE = re.compile(r"```[A-Za-z_]*")


def _fence_end(text: str, i: int) -> int:
    """The end of a code fence (```lang) that starts at i, or i when none does."""
    if text.startswith("```", i):
        match = _FENCE.match(text, i)
        return match.end() if match else i + 3
    return i


class _Scanner:
    """Quote and bracket state over one argument text: a quote opens only where a value begins,
    a backslash inside a quote escapes the next character, code fences outside quotes are blanks."""

    def __init__(self) -> None:
        self.quote: str | None = None
        self.last = "("  # the last non-blank character outside a quote

    def opens_quote(self, ch: str) -> bool:
        return ch in _QUOTES and self.last in _VALUE_STARTS


def _calls(text: str) -> list[tuple[str, str | None]]:
    """Every call in the text, left to right, as (name, raw arguments), raw None for a call that is
    never closed. A closed call's arguments are skipped, not searched; a call nested in a call that is
    never closed counts on its own. One pass: every open call is a frame on one stack."""
    openers = {match.end() - 1: match.group(1) for match in _CALL.finditer(text)}
    found: list[tuple[int, str, str | None]] = []
    # a frame: [name, start of its arguments, bracket depth, calls closed inside it]
    stack: list[list[Any]] = []
    state = _Scanner()
    i, n = 0, len(text)
    positions = iter(sorted(openers))
    while i < n:
        if not stack:
            i = next((p for p in positions if p >= i), n)
            if i >= n:
                break
            stack.append([openers[i], i + 1, 1, []])
            state = _Scanner()
            i += 1
            continue
        ch = text[i]
        if state.quote:
            if ch == "\\":
                i += 2
                continue
            if ch == state.quote:
                state.quote = None
                state.last = ch
            i += 1
            continue
        fence = _fence_end(text, i)
        if fence > i:
            i = fence
            continue
        if state.opens_quote(ch):
            state.quote = _QUOTES[ch]
        elif ch == "(" and i in openers:
            stack.append([openers[i], i + 1, 1, []])
        elif ch == "(":
            stack[-1][2] += 1
        elif ch == ")":
            frame = stack[-1]
            frame[2] -= 1
            if frame[2] == 0:
                stack.pop()
                call = (frame[1] - 1, frame[0], text[frame[1] : i])
                (stack[-1][3] if stack else found).append(call)
        if not ch.isspace():
            state.last = ch
        i += 1
    for frame in stack:  # never closed: the frame itself and what closed inside it count
        found.append((frame[1] - 1, frame[0], None))
        found.extend(frame[3])
    found.sort(key=lambda call: call[0])
    return [(name, raw) for _, name, raw in found]


def _without_fences(raw: str) -> str:
    """The argument text with code fences outside quotes blanked; quoted text is kept exactly."""
    if "```" not in raw:
        return raw
    out, state, i = [], _Scanner(), 0
    while i < len(raw):
        ch = raw[i]
        if state.quote:
            if ch == "\\" and i + 1 < len(raw):
                out.append(raw[i : i + 2])
                i += 2
                continue
            if ch == state.quote:
                state.quote, state.last = None, ch
            out.append(ch)
            i += 1
            continue
        fence = _fence_end(raw, i)
        if fence > i:
            out.append(" ")
            i = fence
            continue
        if state.opens_quote(ch):
            state.quote = _QUOTES[ch]
        if not ch.isspace():
            state.last = ch
        out.append(ch)
        i += 1
    return "".join(out)


def _split_args(raw: str) -> list[str]:
    args, current, depth, i = [], [], 0, 0
    state = _Scanner()
    while i < len(raw):
        ch = raw[i]
        if state.quote:
            current.append(ch)
            if ch == "\\" and i + 1 < len(raw):
                current.append(raw[i + 1])
                i += 2
                continue
            if ch == state.quote:
                state.quote, state.last = None, ch
            i += 1
            continue
        if state.opens_quote(ch):
            state.quote = _QUOTES[ch]
            current.append(ch)
        elif ch in "([{":
            depth += 1
            current.append(ch)
        elif ch in ")]}":
            depth -= 1
            current.append(ch)
        elif ch == "," and depth == 0:
            args.append("".join(current).strip())
            current = []
        else:
            current.append(ch)
        if not ch.isspace():
            state.last = ch
        i += 1
    tail = "".join(current).strip()
    if tail or args:
        args.append(tail)
    return args


def _unquote(value: str) -> tuple[str, bool]:
    value = value.strip()
    if len(value) >= 2 and value[0] in _QUOTES and value[-1] == _QUOTES[value[0]]:
        if value[0] == '"':
            try:
                return json.loads(value), True
            except json.JSONDecodeError:
                pass
        inner = value[1:-1]
        return re.sub(r"\\(.)", r"\1", inner), True
    return value, False


def _key_value(arg: str) -> tuple[str | None, str]:
    match = re.match(r"^\s*([A-Za-z_][A-Za-z_0-9]*)\s*[=:]\s*(.*)$", arg, re.DOTALL)
    if match and arg.strip()[0] not in _QUOTES:
        return match.group(1).lower(), match.group(2)
    return None, arg


_INT = re.compile(r"(?:(?:element|id|no\.?|number|cell)\s*|\[\s*)?(?:#\s*)?(-?\d+)\s*\]?", re.IGNORECASE)


def _shown(value: str, limit: int = 40) -> str:
    value = value.strip()
    return repr(value) if len(value) <= limit else f"{value[:limit]!r}… ({len(value)} characters)"


def _as_int(value: str, what: str) -> int:
    text, _ = _unquote(value)
    match = _INT.fullmatch(text.strip())
    if not match:
        raise ActionParseError(f"{what} must be a number, got {_shown(value)}")
    digits = match.group(1).lstrip("-")
    if len(digits) > MAX_ID_DIGITS:
        raise ActionParseError(
            f"{what} has {len(digits)} digits: no screen has such an element or cell (at most {MAX_ID_DIGITS} digits)",
            reason="bad_target",
        )
    return int(match.group(1))


def _as_float(value: str, what: str) -> float:
    text, _ = _unquote(value)
    try:
        return float(text)
    except ValueError:
        raise ActionParseError(f"{what} must be a number, got {_shown(value)}") from None


def _target_from(args: list[str], name: str) -> Target:
    keyed = {}
    positional = []
    for arg in args:
        key, value = _key_value(arg)
        if key is None:
            positional.append(value)
        else:
            keyed[key] = value
    if "area" in keyed and not re.fullmatch(r"\s*-?\d+\s*", _unquote(keyed["area"])[0]):
        keyed.setdefault("subarea", keyed.pop("area"))  # AppAgent's `area` is a cell; a word is a sub-area
    if "x" in keyed and "y" in keyed:
        return Point(_as_float(keyed["x"], "x"), _as_float(keyed["y"], "y"))
    target = next((keyed[k] for k in keyed if k in _TARGET_KEYS | _CELL_KEYS), None)
    area = next((keyed[k] for k in keyed if k in _AREA_KEYS), None)
    if target is None and positional:
        target = positional.pop(0)
    if area is None and positional:
        area = positional.pop(0)
    unknown = [k for k in keyed if k not in _TARGET_KEYS | _CELL_KEYS | _AREA_KEYS]
    if unknown:
        raise ActionParseError(f"{name}() does not take {', '.join(unknown)}: write {name}(id)")
    if target is None:
        raise ActionParseError(f"{name}() needs the id of an element, e.g. {name}(5)")
    if area is not None:
        area_text, quoted = _unquote(area)
        try:
            return Point(_as_float(target, "x"), float(area_text))
        except ValueError:
            pass
        area_name = area_text.strip().lower().replace(" ", "-").replace("_", "-")
        area_name = {"middle": "center", "centre": "center"}.get(area_name, area_name)
        if area_name not in GRID_AREAS:
            raise ActionParseError(f"unknown sub-area {area_text!r}: use one of {', '.join(GRID_AREAS)}")
        return Cell(_as_int(target, "the cell"), area_name)
    return _as_int(target, f"the id in {name}()")


def _text_from(args: list[str], raw: str) -> str:
    if len(args) == 1:
        key, value = _key_value(args[0])
        if key in _TEXT_KEYS:
            return _unquote(value)[0]
    text, quoted = _unquote(raw)
    if quoted:
        return text
    key, value = _key_value(raw)
    if key in _TEXT_KEYS:
        return _unquote(value)[0]
    return raw.strip()


def _direction_from(args: list[str]) -> tuple[str, int | None]:
    direction, target = None, None
    for arg in args:
        key, value = _key_value(arg)
        if key in _TARGET_KEYS:
            target = _as_int(value, "the list id in Scroll()")
        elif key in _DIRECTION_KEYS or (key is None and direction is None):
            word = _unquote(value)[0].strip().lower()
            word = {"upward": "up", "upwards": "up", "downward": "down", "downwards": "down"}.get(word, word)
            if word not in DIRECTIONS:
                raise ActionParseError(f"unknown scroll direction {word!r}: use up, down, left or right")
            direction = word
        elif key is None:
            target = _as_int(value, "the list id in Scroll()")
        else:
            raise ActionParseError(f'Scroll() does not take {key}: write Scroll("down")')
    if direction is None:
        raise ActionParseError('Scroll() needs a direction: Scroll("up"), "down", "left" or "right"')
    return direction, target


def _build(kind: str, raw: str, name: str) -> Action:
    raw = _without_fences(raw)
    args = _split_args(raw)
    if kind == "tap":
        return Tap(_target_from(args, "Tap"))
    if kind == "long":
        return LongPress(_target_from(args, "Long_press"))
    if kind == "text":
        if not raw.strip():
            raise ActionParseError('Text() needs the words to type, e.g. Text("hello")')
        return Text(_text_from(args, raw))
    if kind == "scroll":
        return Scroll(*_direction_from(args))
    if kind == "back":
        return Back()
    return Finish()


def parse_action(reply: str) -> Action:
    """Find the action in an LLM reply; raise ActionParseError with advice when there is none."""
    if not isinstance(reply, str) or not reply.strip():
        raise ActionParseError(f"the reply was empty: end it with one function call, {FUNCTION_HELP}")
    if len(reply) > MAX_REPLY_CHARS:
        raise ActionParseError(
            f"the reply has {len(reply)} characters, more than the {MAX_REPLY_CHARS} read: "
            f"answer briefly and end with one function call, {FUNCTION_HELP}"
        )
    text = reply
    labels = list(_FUNCTION_LABEL.finditer(text))
    sections = [text[labels[-1].end() :], text] if labels else [text]
    error: ActionParseError | None = None
    for section in sections:
        for name, raw in reversed(_calls(section)):
            if raw is None:
                error = error or ActionParseError(f"the call {name}( is not closed: a ')' is missing")
                continue
            try:
                return _build(_NAMES[name.lower()], raw, name)
            except ActionParseError as exc:
                error = error or exc
        bare = list(_BARE.finditer(section))
        if bare:
            return _build(_NAMES[bare[-1].group(1).lower()], "", bare[-1].group(1))
        if error:
            raise error
    raise ActionParseError(f"no function call found: end the reply with one of {FUNCTION_HELP}")
