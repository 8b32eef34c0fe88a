"""The built-in confirmers: who says yes to an action that may not be undone.

- `terminal` (default): asks at the terminal; with no terminal to ask (a service, a pipe) it says so
  and denies;
- `always-yes` / `always-no`: for benchmarks and tests;
- `callback`: calls a Python function `module:function(request) -> bool` (a voice front-end, a GUI).
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable

from .. import hookimpl
from ..errors import PluginError
from .request import ConfirmRequest


class TerminalConfirmer:
    def __init__(self, default_yes: bool = False):
        self.default_yes = default_yes

    def confirm(self, request: ConfirmRequest) -> bool:
        if not (sys.stdin and sys.stdin.isatty()):
            print(
                f"periguru: {request.action} needs your yes ({request.why}), and there is no terminal to ask: "
                "denied. Run periguru at a terminal, or pick another confirmer (+confirmer=callback).",
                file=sys.stderr,
                flush=True,
            )
            return False
        hint = "[Y/n]" if self.default_yes else "[y/N]"
        print(f"\n{request.question} {hint} ", end="", file=sys.stderr, flush=True)
        answer = sys.stdin.readline().strip().lower()
        return self.default_yes if not answer else answer in ("y", "yes")


class AlwaysYes:
    def confirm(self, request: ConfirmRequest) -> bool:
        return True


class AlwaysNo:
    def confirm(self, request: ConfirmRequest) -> bool:
        return False


class CallbackConfirmer:
    def __init__(self, function: str = ""):
        module, _, name = function.partition(":")
        if not module or not name:
            raise PluginError(f"confirmer.function must name a function as 'package.module:function', not {function!r}")
        try:
            self.function: Callable[[ConfirmRequest], bool] = getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError) as error:
            raise PluginError(f"cannot load the confirmer function {function!r}: {error}") from None

    def confirm(self, request: ConfirmRequest) -> bool:
        return bool(self.function(request))


@hookimpl
def register_confirmers(register):
    register("terminal", TerminalConfirmer)
    register("always-yes", AlwaysYes)
    register("always-no", AlwaysNo)
    register("callback", CallbackConfirmer)
