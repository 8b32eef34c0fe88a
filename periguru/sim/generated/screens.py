"""A procedural screen: a random layout recipe (toolbar, tabs, sections, bottom bar, FAB, drawer,
overflow menu) filled with random content, as a one-screen app spec plus the tasks it allows."""

from __future__ import annotations

import random

from . import content as C
from .builder import Candidate, ScreenBuilder
from .sections import SECTIONS

# Layout recipes: the body sections, top to bottom, and which chrome each may have.
RECIPES = {
    "inbox": (["list"], {"drawer", "fab", "tabs", "actions"}),
    "settings": (["settings", "settings"], {"back", "actions"}),
    "form": (["decor", "form"], {"back"}),
    "shop": (["chips", "grid"], {"actions", "bottom_nav"}),
    "player": (["media"], {"back", "overflow"}),
    "profile": (["profile", "grid"], {"back", "overflow", "actions"}),
    "feed": (["carousel", "list"], {"actions", "bottom_nav", "drawer"}),
    "browse": (["long_list"], {"actions", "fab", "back"}),
    "dashboard": (["decor", "chips", "list"], {"drawer", "overflow", "bottom_nav"}),
    "signup": (["decor", "form"], {"back", "overflow"}),
    "gallery": (["grid", "list"], {"tabs", "fab", "actions"}),
}


def _toolbar(b: ScreenBuilder, title: str, chrome: set) -> dict:
    rng = b.rng
    toolbar: dict = {"title": title, "style": rng.choice(["small", "small", "center", "large"])}
    if "drawer" in chrome:
        toolbar["nav"] = "menu"
    elif "back" in chrome:
        toolbar["nav"] = "back"
    actions = []
    if "actions" in chrome:
        for icon, desc, ask in b.pick(C.ACTIONS, rng.randint(1, 3)):
            actions.append({"icon": icon, "desc": desc, "on_tap": b.action(icon)})
            b.add(Candidate("icon", ask, f"last == {icon!r}", [{"tap": {"desc": desc}}], ["icon"]))
    if "overflow" in chrome:
        options = b.pick(C.MENU_OPTIONS, rng.randint(3, 5))
        b.modals["overflow"] = {
            "style": "menu",
            "options": [{"label": label, "on_tap": b.action(value)} for label, value in options],
        }
        actions.append({"icon": "more_vert", "desc": "More options", "on_tap": [{"open": "overflow"}]})
        label, value = rng.choice(options)
        b.add(
            Candidate(
                "popup",
                f"Use the menu to {label[0].lower() + label[1:]}",
                f"last == {value!r}",
                [{"tap": {"desc": "More options"}}, {"tap": {"text": label}}],
                ["icon", "popup"],
            )
        )
    if actions:
        toolbar["actions"] = actions
    return toolbar


def _drawer(b: ScreenBuilder, title: str) -> dict:
    rng = b.rng
    labels = rng.choice(
        [
            ["Inbox", "Starred", "Sent", "Drafts", "Trash"],
            ["Home", "Library", "Downloads", "Settings"],
            ["Dashboard", "Reports", "Team", "Billing", "Help"],
            ["Explore", "Saved", "Trips", "Account"],
        ]
    )
    items = []
    for label in labels:
        value = label.lower()
        items.append(
            {
                "icon": {
                    "inbox": "inbox",
                    "starred": "star_border",
                    "sent": "send",
                    "drafts": "drafts",
                    "trash": "delete_outline",
                    "home": "home",
                    "library": "library_books",
                    "downloads": "download",
                    "settings": "settings",
                    "dashboard": "dashboard",
                    "reports": "insights",
                    "team": "group",
                    "billing": "credit_card",
                    "help": "help_outline",
                    "explore": "explore",
                    "saved": "bookmark_border",
                    "trips": "flight",
                    "account": "account_circle",
                }[value],
                "label": label,
                "on_tap": b.action(f"drawer:{value}"),
            }
        )
    b.add(
        Candidate(
            "drawer",
            "Open the navigation menu",
            "drawer",
            [{"tap": {"desc": "Open navigation drawer"}}],
            ["icon", "drawer"],
        )
    )
    label = rng.choice(labels[1:])
    b.add(
        Candidate(
            "drawer_item",
            f"Go to {label} using the side menu",
            f"last == 'drawer:{label.lower()}'",
            [{"tap": {"desc": "Open navigation drawer"}}, {"tap": {"text": label}}],
            ["icon", "drawer"],
        )
    )
    return {
        "header": {
            "title": title,
            "subtitle": f"{rng.choice(C.FIRST).lower()}@example.com",
            "avatar": f"avatar:{title}",
        },
        "items": items,
    }


def _tabs(b: ScreenBuilder) -> dict:
    labels = b.rng.choice(C.TAB_SETS)
    b.state["tab"] = labels[0]
    target = b.rng.choice(labels[1:])
    b.add(Candidate("tabs", f"Switch to the {target} tab", f"tab == {target!r}", [{"tap": {"text": target}}], ["tabs"]))
    return {"var": "tab", "items": [{"label": label, "value": label} for label in labels]}


def _bottom_nav(b: ScreenBuilder) -> dict:
    items = b.rng.choice(C.NAV_SETS)
    b.state["section"] = items[0][1]
    icon, target = b.rng.choice(items[1:])
    b.add(Candidate("bottom_nav", f"Go to {target}", f"section == {target!r}", [{"tap": {"text": target}}], ["tabs"]))
    return {"var": "section", "items": [{"icon": i, "label": label, "value": label} for i, label in items]}


def _fab(b: ScreenBuilder) -> dict:
    icon, desc, ask = b.rng.choice(C.FABS)
    b.add(Candidate("fab", ask, "last == 'fab'", [{"tap": {"desc": desc}}], ["icon"]))
    fab = {"icon": icon, "desc": desc, "on_tap": b.action("fab")}
    if b.rng.random() < 0.3:
        fab["label"] = desc
    return fab


def generate_screen(rng: random.Random, app_id: str, dark: bool = False) -> tuple[dict, list[Candidate]]:
    """A one-screen app spec (a plain dict in the app-file format) and the tasks it allows."""
    recipe = rng.choice(sorted(RECIPES))
    sections, allowed = RECIPES[recipe]
    chrome = {c for c in sorted(allowed) if rng.random() < 0.65}
    if "drawer" in chrome:
        chrome.discard("back")
    b = ScreenBuilder(rng)
    screen: dict = {}
    if "tabs" in chrome:
        screen["tabs"] = _tabs(b)
    for name in sections:
        SECTIONS[name](b)
    if rng.random() < 0.3 and "decor" not in sections:
        SECTIONS["decor"](b)
    title = rng.choice(b.titles or C.TITLES)
    screen = {"title": title, "toolbar": _toolbar(b, title, chrome), **screen, "body": b.body}
    if "drawer" in chrome:
        screen["drawer"] = _drawer(b, title)
    if "bottom_nav" in chrome:
        screen["bottom_nav"] = _bottom_nav(b)
    if "fab" in chrome:
        screen["fab"] = _fab(b)
    if not dark and recipe in ("form", "signup", "player", "profile") and rng.random() < 0.4:
        screen["background"] = f"pattern:{app_id}"
    app = {
        "id": app_id,
        "name": title,
        "domain": "other",
        "color": rng.choice(C.COLORS),
        "start": "main",
        "data": b.data,
        "state": b.state,
        "modals": b.modals,
        "screens": {"main": screen},
    }
    return app, b.candidates
