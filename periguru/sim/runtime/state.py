"""Everything that changes while the phone runs: app variables, back stack, overlays, keyboard."""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

from ..spec.model import AppSpec


@dataclass
class Entry:
    """One screen on the back stack, with its scroll positions (pixels, by scroll-area key)."""

    screen: str
    scroll: dict = field(default_factory=dict)


@dataclass
class KeyboardState:
    visible: bool = False
    page: str = "letters"  # letters | symbols
    shift: bool = False


@dataclass
class Focus:
    key: str  # the text field's widget key
    var: str
    id: str = ""
    on_submit: list = field(default_factory=list)
    multiline: bool = False
    context: dict = field(default_factory=dict)


class PhoneState:
    def __init__(self, app: AppSpec, overrides: dict | None = None, start=None):
        """`start`: a screen name, or the back stack as a list of screen names (bottom first)."""
        self.app = app
        self.vars = app.initial_state()
        for name, value in (overrides or {}).items():
            self.vars[name] = copy.deepcopy(value)
        screens = [start] if isinstance(start, str) else list(start or [app.start])
        self.stack: list[Entry] = [Entry(screen) for screen in screens]
        self.modal: tuple[str, dict] | None = None
        self.drawer = False
        self.keyboard = KeyboardState()
        self.focus_info: Focus | None = None
        self.toast: str | None = None
        self.pages: dict[str, int] = {}
        self.taps = 0

    @property
    def screen(self) -> str:
        return self.stack[-1].screen

    @property
    def focus(self) -> str | None:
        return self.focus_info.key if self.focus_info else None

    def scroll_of(self, key: str) -> float:
        return self.stack[-1].scroll.get(key, 0.0)

    def set_scroll(self, key: str, value: float) -> None:
        self.stack[-1].scroll[key] = float(value)

    def namespace(self) -> dict:
        """What expressions see: data, variables and the phone's own state."""
        modal_name = self.modal[0] if self.modal else None
        return {
            **self.app.data,
            **self.vars,
            "screen": self.screen,
            "stack": [e.screen for e in self.stack],
            "modal": modal_name,
            "drawer": self.drawer,
            "keyboard": self.keyboard.visible,
            "focus": (self.focus_info.id or self.focus_info.key) if self.focus_info else None,
            "toast": self.toast,
            "taps": self.taps,
        }

    def snapshot(self) -> dict:
        """`phone.state`: a copy of the variables plus the phone's own state."""
        data = copy.deepcopy(self.vars)
        ns = self.namespace()
        for name in ("screen", "stack", "modal", "drawer", "keyboard", "focus", "toast", "taps"):
            data[name] = ns[name]
        return data

    # ------------------------------------------------------------------ navigation
    def blur(self) -> None:
        self.focus_info = None
        self.keyboard = KeyboardState()

    def push(self, screen: str) -> None:
        self.blur()
        self.modal, self.drawer = None, False
        self.stack.append(Entry(screen))

    def replace(self, screen: str) -> None:
        self.blur()
        self.modal, self.drawer = None, False
        self.stack[-1] = Entry(screen)

    def switch(self, screen: str) -> None:
        """A bottom-navigation destination: the back stack becomes just that screen."""
        self.blur()
        self.modal, self.drawer = None, False
        self.stack = [Entry(screen)]

    def home(self) -> None:
        self.blur()
        self.modal, self.drawer = None, False
        self.stack = [Entry(self.app.start)]

    def close_modal(self) -> None:
        """The modal goes, and with it the keyboard of any of its text fields."""
        self.modal = None
        self.blur()

    def leave(self) -> None:
        """The `back` effect: close the keyboard, the modal and the drawer, then go back one screen
        (at the bottom of the back stack only the overlays close)."""
        self.blur()
        self.modal, self.drawer = None, False
        if len(self.stack) > 1:
            self.stack.pop()

    def back(self) -> bool:
        """The system Back: keyboard, then modal, then drawer, then one screen. False if nothing to do."""
        if self.keyboard.visible:
            self.blur()
            return True
        if self.modal is not None:
            self.close_modal()
            return True
        if self.drawer:
            self.drawer = False
            return True
        if len(self.stack) > 1:
            self.stack.pop()
            self.blur()
            return True
        return False
