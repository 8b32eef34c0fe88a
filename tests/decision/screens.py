"""Perceived screens as perception hands them over, for the decision tests."""

from __future__ import annotations

from periguru.actions import Action, format_action
from periguru.elements import Element
from periguru.episode import Outcome, Step
from periguru.geometry import Box
from periguru.prompt import build_prompt
from periguru.screen import Screen
from periguru.stages import Example, Prompt, PromptParts
from periguru.targets import GridTargets


class Ids:
    def __init__(self):
        self.next = 1

    def __call__(self) -> int:
        self.next += 1
        return self.next - 1


def element(
    ids: Ids,
    cls: str,
    y: float,
    text: str = "",
    label: str = "",
    x0: float = 40,
    x1: float = 1040,
    h: float = 80,
    children=(),
) -> Element:
    return Element(ids(), cls, Box(x0, y, x1, y + h), text=text, label=label, children=list(children))


def screen_of(*roots: Element, width: int = 1080, height: int = 2340) -> Screen:
    screen = Screen(image=None, width=width, height=height, elements=list(roots))
    screen.order = [e.id for e in sorted(screen.walk(), key=lambda e: (e.box.y0, e.box.x0))]
    return screen


def settings() -> Screen:
    ids = Ids()
    return screen_of(
        element(ids, "Text", 150, "Settings"),
        element(ids, "Icon", 150, label="search", x0=940),
        element(ids, "Text", 300, "Wi-Fi"),
        element(ids, "Switch", 300, x0=900),
        element(ids, "Text", 420, "Bluetooth"),
        element(ids, "Text", 540, "Display"),
        element(ids, "Text", 660, "Battery"),
    )


def home() -> Screen:
    ids = Ids()
    return screen_of(
        element(ids, "UpperTaskBar", 0, h=60, children=[element(ids, "Text", 10, "12:30", h=40)]),
        *(
            element(
                ids, "Icon", 1800 + 260 * (i // 4), label=name, x0=60 + 250 * (i % 4), x1=220 + 250 * (i % 4), h=160
            )
            for i, name in enumerate(["phone", "chat", "camera", "settings", "music", "mail"])
        ),
        element(ids, "Text", 200, "Good morning", h=120),
    )


def songs(count: int = 5) -> Screen:
    ids = Ids()
    items = [
        element(
            ids,
            "ListItem",
            300 + 150 * i,
            h=140,
            children=[
                element(ids, "Image", 310 + 150 * i, x1=160, h=120),
                element(ids, "Text", 320 + 150 * i, f"Song {chr(65 + i)}", x0=200),
            ],
        )
        for i in range(count)
    ]
    return screen_of(
        element(ids, "Text", 150, "Music"),
        element(ids, "TextButton", 150, "Play all", x0=800),
        element(ids, "List", 300, h=150 * count, children=items),
    )


def chat(keyboard: bool = False, typed: str = "") -> Screen:
    ids = Ids()
    roots = [
        element(ids, "Icon", 120, label="arrow_back", x1=140),
        element(ids, "Text", 120, "Alice", x0=200),
        element(ids, "Text", 600, "See you tomorrow!"),
        element(ids, "EditText", 1300 if keyboard else 2100, typed or "Message", x1=900),
        element(ids, "Icon", 1300 if keyboard else 2100, label="send", x0=940),
    ]
    if keyboard:
        roots.append(element(ids, "Keyboard", 1450, h=800, children=[element(ids, "Text", 1500, "q", x1=120)]))
    return screen_of(*roots)


def contacts() -> Screen:
    ids = Ids()
    return screen_of(
        element(ids, "EditText", 150, "Search contacts"),
        *(element(ids, "Text", 300 + 120 * i, name) for i, name in enumerate(["Alice", "Bob", "Carol"])),
    )


def find(screen: Screen, content: str) -> int:
    return next(e.id for e in screen.walk() if e.content == content)


def prompt_for(
    task: str, screen: Screen, history=(), example: Example | None = None, grid: bool = False, screens=()
) -> Prompt:
    """The prompt a formatter would give; `screens`: the screen each step of `history` was decided on."""
    text = "\n".join(f"{e.id} {e.cls} {e.content}" for e in screen.walk())
    parts = PromptParts(screen_text=text)
    if grid:
        parts = PromptParts(
            screen_text="a grid of 13 rows and 6 columns",
            legend="Here id is a grid cell number.",
            targets=GridTargets(rows=13, columns=6, width=screen.width, height=screen.height),
        )
    return build_prompt(task, screen, parts, list(history), example, screens=list(screens))


def done(index: int, action: Action, reply: str = "", ok: bool = True, feedback: str = "") -> Step:
    return Step(
        index=index,
        prompt="",
        reply=reply or f"Function: {format_action(action)}",
        action=action,
        outcome=Outcome(ok, feedback or ("done" if ok else "failed")),
    )
