"""A small, safe subset of Python for conditions and computed values, and `{expr}` templates.

Records are plain dicts; `a.b` reads the field `b` (None when absent, or when `a` is None), so a
template over a record that is not set yet shows nothing instead of failing.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass, field
from typing import Any

from ..errors import SpecError

STR_METHODS = frozenset({"lower", "upper", "strip", "startswith", "endswith", "replace", "title"})

# Bounds on what one expression may cost; passing one is a SpecError at the expression's file:line.
MAX_SOURCE_CHARS = 2_000  # an expression's text
MAX_DEPTH = 40  # operators and calls nested in each other
MAX_SIZE = 100_000  # characters or items of a value built with `*` or `+` (or str.replace)
MAX_WORK = 1_000_000  # per evaluation: comprehension steps plus the sizes of values built
MAX_FORMAT_WIDTH = 1_000  # width and precision in fmt(value, spec)
MAX_INT_BITS = 4_096  # a product of whole numbers

_ALLOWED = (
    ast.Expression,
    ast.BoolOp,
    ast.And,
    ast.Or,
    ast.UnaryOp,
    ast.Not,
    ast.USub,
    ast.UAdd,
    ast.BinOp,
    ast.Add,
    ast.Sub,
    ast.Mult,
    ast.Div,
    ast.FloorDiv,
    ast.Mod,
    ast.Compare,
    ast.Eq,
    ast.NotEq,
    ast.Lt,
    ast.LtE,
    ast.Gt,
    ast.GtE,
    ast.In,
    ast.NotIn,
    ast.Is,
    ast.IsNot,
    ast.IfExp,
    ast.Name,
    ast.Load,
    ast.Store,
    ast.Constant,
    ast.List,
    ast.Tuple,
    ast.Dict,
    ast.Attribute,
    ast.Subscript,
    ast.Slice,
    ast.Call,
    ast.ListComp,
    ast.GeneratorExp,
    ast.comprehension,
    ast.keyword,
)


def _contains(haystack, needle) -> bool:
    if haystack is None or needle is None:
        return False
    if isinstance(haystack, (list, tuple)):
        return any(_contains(h, needle) for h in haystack)
    return str(needle).strip().lower() in str(haystack).lower()


def _count(values, value) -> int:
    return sum(1 for v in values or [] if v == value)


def _ids(records) -> list:
    return [r.get("id") if isinstance(r, dict) else r for r in records or []]


def _find(records, record_id):
    return next((r for r in records or [] if isinstance(r, dict) and r.get("id") == record_id), None)


def _lower(value) -> str:
    return "" if value is None else str(value).lower()


def _upper(value) -> str:
    return "" if value is None else str(value).upper()


def _fmt(value, spec: str = "") -> str:
    if value is None:
        return ""
    spec = str(spec)
    if len(spec) > 40 or any(int(n) > MAX_FORMAT_WIDTH for n in re.findall(r"\d+", spec)):
        raise ValueError(f"the format {spec[:40]!r} asks for a width or precision over {MAX_FORMAT_WIDTH}")
    return format(value, spec)


def _sum(values, start=0):
    """sum() of numbers (a list or text start would copy the total again at every item)."""
    if isinstance(start, bool) or not isinstance(start, (int, float)):
        raise ValueError("sum() adds numbers; to join lists or texts use join()")
    return sum(values, start)


def _join(values, separator: str = ", ") -> str:
    return str(separator).join("" if v is None else str(v) for v in values or [])


FUNCTIONS = {
    "len": lambda v: 0 if v is None else len(v),
    "str": str,
    "int": int,
    "float": float,
    "round": round,
    "min": min,
    "max": max,
    "sum": _sum,
    "any": any,
    "all": all,
    "sorted": sorted,
    "lower": _lower,
    "upper": _upper,
    "contains": _contains,
    "count": _count,
    "ids": _ids,
    "find": _find,
    "fmt": _fmt,
    "join": _join,
}

# Names every expression may use besides the app's data and state variables.
CONTEXT_NAMES = frozenset(
    {"item", "index", "row", "screen", "stack", "modal", "drawer", "keyboard", "focus", "toast", "taps", "value"}
)


def _sized(value):
    size = len(value) if isinstance(value, (str, list, tuple)) else 0
    if size > MAX_SIZE:
        raise ValueError(f"the value would have {size} items or characters, more than {MAX_SIZE}")
    return value


def _replace(text: str):
    def replace(old, new, count=-1):
        if isinstance(old, str) and isinstance(new, str):
            hits = text.count(old) if old else len(text) + 1
            hits = hits if count is None or count < 0 else min(hits, count)
            if len(text) + hits * (len(new) - len(old)) > MAX_SIZE:
                raise ValueError(f"replace() would make more than {MAX_SIZE} characters")
        return text.replace(old, new, count)

    return replace


def _get(obj, name: str):
    if obj is None:
        return None
    if isinstance(obj, dict):
        return obj.get(name)
    if isinstance(obj, str) and name in STR_METHODS:
        return _replace(obj) if name == "replace" else getattr(obj, name)
    raise TypeError(f"{type(obj).__name__} has no field {name!r}")


class _Budget:
    """What one evaluation may spend (MAX_WORK): comprehension steps and the sizes of built values."""

    def __init__(self) -> None:
        self.left = MAX_WORK

    def spend(self, units: int) -> None:
        self.left -= units
        if self.left < 0:
            raise ValueError(
                f"the expression does more than {MAX_WORK} steps (loops over loops, or values built again and again)"
            )

    def iterate(self, values):
        for value in values:
            self.spend(1)
            yield value

    def mul(self, a, b):
        for seq, times in ((a, b), (b, a)):
            if isinstance(seq, (str, list, tuple)) and isinstance(times, int):
                size = len(seq) * max(times, 0)
                if size > MAX_SIZE:
                    raise ValueError(f"repeating {len(seq)} items {times} times makes more than {MAX_SIZE}")
                self.spend(size)
        if isinstance(a, int) and isinstance(b, int) and a.bit_length() + b.bit_length() > MAX_INT_BITS:
            raise ValueError(f"the product has more than {MAX_INT_BITS} bits")
        return a * b

    def add(self, a, b):
        result = _sized(a + b)
        if isinstance(result, (str, list, tuple)):
            self.spend(len(result))
        return result


class _Rewrite(ast.NodeTransformer):
    """`a.b` becomes `_get(a, "b")` so that records are dicts and nothing else is reachable."""

    def visit_Attribute(self, node):
        self.generic_visit(node)
        return ast.copy_location(
            ast.Call(func=ast.Name(id="_get", ctx=ast.Load()), args=[node.value, ast.Constant(node.attr)], keywords=[]),
            node,
        )

    def visit_BinOp(self, node):
        """`a * b` and `a + b` are counted and bounded (MAX_SIZE, MAX_WORK)."""
        self.generic_visit(node)
        if isinstance(node.op, (ast.Mult, ast.Add)):
            name = "_mul" if isinstance(node.op, ast.Mult) else "_add"
            return ast.copy_location(
                ast.Call(func=ast.Name(id=name, ctx=ast.Load()), args=[node.left, node.right], keywords=[]), node
            )
        return node

    def visit_comprehension(self, node):
        """Each step of a comprehension is counted (MAX_WORK)."""
        self.generic_visit(node)
        node.iter = ast.Call(func=ast.Name(id="_iter", ctx=ast.Load()), args=[node.iter], keywords=[])
        return node


def _depth(tree: ast.AST) -> int:
    """How deeply the expression's nodes nest (without recursion)."""
    deepest, todo = 0, [(tree, 1)]
    while todo:
        node, depth = todo.pop()
        deepest = max(deepest, depth)
        todo.extend((child, depth + 1) for child in ast.iter_child_nodes(node))
    return deepest


def _check(tree: ast.AST, source: str, known: frozenset | None) -> None:
    local = {
        n.id
        for c in ast.walk(tree)
        if isinstance(c, ast.comprehension)
        for n in ast.walk(c.target)
        if isinstance(n, ast.Name)
    }
    for node in ast.walk(tree):
        if not isinstance(node, _ALLOWED):
            raise ValueError(f"`{type(node).__name__}` is not allowed here")
        if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            raise ValueError(f"no field may start with '_' ({node.attr})")
        if isinstance(node, ast.Call):
            func = node.func
            if isinstance(func, ast.Name):
                if func.id not in FUNCTIONS:
                    raise ValueError(f"unknown function {func.id}(); allowed: {', '.join(sorted(FUNCTIONS))}")
            elif not (isinstance(func, ast.Attribute) and func.attr in STR_METHODS):
                raise ValueError(
                    f"only the functions {', '.join(sorted(FUNCTIONS))} and the string "
                    f"methods {', '.join(sorted(STR_METHODS))} may be called"
                )
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load):
            if node.id.startswith("_"):
                raise ValueError(f"no name may start with '_' ({node.id})")
            if (
                known is not None
                and node.id not in known
                and node.id not in CONTEXT_NAMES
                and node.id not in local
                and node.id not in FUNCTIONS
            ):
                raise ValueError(f"unknown name {node.id!r}")


@dataclass
class Expr:
    """A compiled expression; `evaluate(namespace)` runs it."""

    source: str
    file: str = ""
    line: int = 0
    code: Any = field(default=None, repr=False, compare=False)
    names: tuple = field(default=(), repr=False, compare=False)  # the variables it reads

    def evaluate(self, namespace: dict):
        budget = _Budget()
        scope = {
            "__builtins__": {},
            "_get": _get,
            **FUNCTIONS,
            **namespace,
            "_iter": budget.iterate,
            "_mul": budget.mul,
            "_add": budget.add,
        }
        try:
            return eval(self.code, scope)
        except Exception as exc:  # any failure inside the expression is the spec's fault
            raise SpecError(
                f"cannot evaluate `{self.source}`: {type(exc).__name__}: {exc}{_values_of(self.names, namespace)}",
                self.file,
                self.line,
            ) from None

    render = evaluate


def _values_of(names: tuple, namespace: dict, limit: int = 60) -> str:
    """` (where a = 1, b = None)`: what the variables of a failed expression held."""
    shown = []
    for name in names[:4]:
        if name in namespace:
            text = repr(namespace[name])
            shown.append(f"{name} = {text if len(text) <= limit else text[: limit - 1] + '…'}")
    return f" (where {', '.join(shown)})" if shown else ""


def _read_names(tree: ast.AST) -> tuple:
    local = {
        n.id
        for c in ast.walk(tree)
        if isinstance(c, ast.comprehension)
        for n in ast.walk(c.target)
        if isinstance(n, ast.Name)
    }
    names = [
        n.id
        for n in ast.walk(tree)
        if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load) and n.id not in local and n.id not in FUNCTIONS
    ]
    return tuple(dict.fromkeys(names))


def compile_expr(source, file: str = "", line: int = 0, known: frozenset | None = None) -> Expr:
    if isinstance(source, bool) or source is None or isinstance(source, (int, float)):
        source = repr(source)
    if not isinstance(source, str) or not source.strip():
        raise SpecError("an expression must be a non-empty string", file, line)
    if len(source) > MAX_SOURCE_CHARS:
        raise SpecError(
            f"an expression of {len(source)} characters: at most {MAX_SOURCE_CHARS} "
            f"(split it, or compute the value in data)",
            file,
            line,
        )
    try:
        tree = ast.parse(source.strip(), mode="eval")
        if _depth(tree) > MAX_DEPTH:
            raise ValueError(f"it nests more than {MAX_DEPTH} deep")
        _check(tree, source, known)
        names = _read_names(tree)
        tree = ast.fix_missing_locations(_Rewrite().visit(tree))
        code = compile(tree, f"{file}:{line}", "eval")
    except SyntaxError as exc:
        raise SpecError(f"`{_short(source)}` is not a valid expression: {exc.msg}", file, line) from None
    except ValueError as exc:
        raise SpecError(f"in `{_short(source)}`: {exc}", file, line) from None
    except (RecursionError, MemoryError):
        raise SpecError(f"`{_short(source)}` nests too deeply (at most {MAX_DEPTH} levels)", file, line) from None
    return Expr(source, file, line, code, names)


def _short(source: str, limit: int = 120) -> str:
    return source if len(source) <= limit else source[:limit] + "…"


@dataclass
class Template:
    """Text with `{expression}` parts. A template that is a single `{expr}` keeps the value's type."""

    source: str
    parts: list = field(default_factory=list)

    @property
    def is_constant(self) -> bool:
        return all(isinstance(p, str) for p in self.parts)

    def render(self, namespace: dict):
        if len(self.parts) == 1 and isinstance(self.parts[0], Expr):
            return self.parts[0].evaluate(namespace)
        out = []
        for part in self.parts:
            if isinstance(part, str):
                out.append(part)
            else:
                value = part.evaluate(namespace)
                out.append("" if value is None else _show(value))
        return "".join(out)

    evaluate = render

    def text(self, namespace: dict) -> str:
        value = self.render(namespace)
        return "" if value is None else _show(value)


def _show(value) -> str:
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def _pieces(source: str, file: str, line: int) -> list[tuple[str, str]]:
    """Split a template into ("text", ...) and ("expr", ...) pieces."""
    pieces, text, i = [], [], 0
    while i < len(source):
        ch = source[i]
        if ch in "{}" and source[i : i + 2] in ("{{", "}}"):
            text.append(ch)
            i += 2
            continue
        if ch == "}":
            raise SpecError(f"unmatched '}}' in {source!r} (write '}}}}' for a literal brace)", file, line)
        if ch != "{":
            text.append(ch)
            i += 1
            continue
        depth, j, quote = 1, i + 1, None
        while j < len(source) and depth:
            c = source[j]
            if quote:
                quote = None if c == quote else quote
            elif c in "'\"":
                quote = c
            elif c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
            j += 1
        if depth:
            raise SpecError(f"unclosed '{{' in {source!r} (write '{{{{' for a literal brace)", file, line)
        if text:
            pieces.append(("text", "".join(text)))
            text = []
        pieces.append(("expr", source[i + 1 : j - 1]))
        i = j
    if text:
        pieces.append(("text", "".join(text)))
    return pieces


def compile_template(source, file: str = "", line: int = 0, known: frozenset | None = None) -> Template:
    if source is None:
        source = ""
    if isinstance(source, bool):
        source = "true" if source else "false"
    if isinstance(source, (int, float)):
        source = _show(source)
    if not isinstance(source, str):
        raise SpecError(f"expected text, got {type(source).__name__}", file, line)
    parts = [
        value if kind == "text" else compile_expr(value, file, line, known)
        for kind, value in _pieces(source, file, line)
    ]
    return Template(source, parts)
