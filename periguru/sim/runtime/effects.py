"""Running effects (docs/app-spec.md, "Effects") against the phone state."""

from __future__ import annotations

import copy

from ..errors import SpecError
from ..spec.model import Effect
from .state import PhoneState


def _namespace(state: PhoneState, context: dict) -> dict:
    ns = state.namespace()
    if state.modal is not None:
        ns.update(state.modal[1])
    ns.update(context)
    return ns


def _list_var(state: PhoneState, name: str, effect: Effect) -> list:
    value = state.vars.get(name)
    if value is None:
        value = state.vars[name] = []
    if not isinstance(value, list):
        raise SpecError(
            f"{effect.kind} needs {name!r} to be a list, but it is {type(value).__name__}", effect.file, effect.line
        )
    return value


def run_effects(state: PhoneState, effects: list[Effect], context: dict | None = None) -> None:
    context = context or {}
    for effect in effects or []:
        _run(state, effect, context)


def _run(state: PhoneState, effect: Effect, context: dict) -> None:
    kind, arg = effect.kind, effect.args
    if kind == "go":
        state.push(arg)
    elif kind == "replace":
        state.replace(arg)
    elif kind == "switch":
        state.switch(arg)
    elif kind == "back":
        state.leave()
    elif kind == "home":
        state.home()
    elif kind == "open":
        if state.app.modal(arg, state.screen) is None:
            raise SpecError(f"modal {arg!r} is not available on screen {state.screen!r}", effect.file, effect.line)
        state.blur()
        modal_context = {k: copy.deepcopy(v) for k, v in context.items() if k in ("item", "index")}
        if state.modal is not None:
            modal_context = {**state.modal[1], **modal_context}
        state.modal = (arg, modal_context)
    elif kind == "close":
        state.close_modal()
    elif kind == "drawer":
        state.drawer = arg == "open"
        state.blur()
    elif kind == "toast":
        state.toast = arg.text(_namespace(state, context))
    elif kind == "toggle":
        state.vars[arg] = not bool(state.vars.get(arg))
    elif kind == "if":
        condition, then, otherwise = arg
        run_effects(state, then if condition.evaluate(_namespace(state, context)) else otherwise, context)
    elif kind in ("set", "increment", "append", "remove", "toggle_in"):
        ns = _namespace(state, context)
        values = {name: value.evaluate(ns) for name, value in arg.items()}
        for name, value in values.items():
            _apply(state, kind, name, value, effect)
    elif kind == "update":
        name, where, changes = arg
        rows = _list_var(state, name, effect)
        ns = _namespace(state, context)
        for row in rows:
            scope = {**ns, "row": row}
            if where.evaluate(scope):
                new = {field: value.evaluate(scope) for field, value in changes.items()}
                if isinstance(row, dict):
                    row.update(new)
    else:
        raise SpecError(f"unknown effect {kind!r}", effect.file, effect.line)


def _apply(state: PhoneState, kind: str, name: str, value, effect: Effect) -> None:
    value = copy.deepcopy(value)
    if kind == "set":
        state.vars[name] = value
    elif kind == "increment":
        try:
            state.vars[name] = (state.vars.get(name) or 0) + value
        except TypeError:
            raise SpecError(f"cannot add {value!r} to {name!r}", effect.file, effect.line) from None
    elif kind == "append":
        _list_var(state, name, effect).append(value)
    elif kind == "remove":
        items = _list_var(state, name, effect)
        items[:] = [v for v in items if v != value]
    elif kind == "toggle_in":
        items = _list_var(state, name, effect)
        if value in items:
            items[:] = [v for v in items if v != value]
        else:
            items.append(value)
