"""Where an unlabelled icon-only button usually sits, for the heuristic backend.

With no icon labeller, a cart, bell, heart or hamburger is an `Icon` that says nothing. Apps put
them in the same few places: screen-level actions (search, cart, notifications, settings, more) at
the right of the top bar, the side menu (or back) at its left, "new ..." on a floating button
at the bottom right, and per-item actions (like, bookmark, share, delete) inside the item. This
module turns the task's words into such a role and lists the icons that fit it, best guess first.
"""
from __future__ import annotations

import re

from ..elements import Element
from ..screen import Screen
from .task_words import stem

# stemmed task word -> role; a role names where to look.
ROLE_WORDS = {
    "toolbar": "cart basket notification alert bell search setting preference option more filter share inbox",
    "side": "menu drawer sidebar hamburger side",
    "new": "new create compose",
    "item": "like favourite favorite wishlist heart bookmark star save hide remove delete pin mute unfollow follow "
            "share report",
}
_ROLE_OF = {stem(w): role for role, ws in ROLE_WORDS.items() for w in ws.split()}
ROLE_ORDER = ("side", "toolbar", "new", "item")


def roles_of(instruction: str, skip: set[str] = frozenset()) -> dict[str, str]:
    """Each icon-ish word of the task (stemmed, in task order) with its role, less the words in
    `skip` (where things go: "to the cart"): {"cart": "toolbar", "menu": "side"}."""
    found: dict[str, str] = {}
    for raw in re.findall(r"[a-z]+", instruction.lower()):
        word = stem(raw)
        role = None if raw in ("news", "set") else _ROLE_OF.get(word)
        if role == "toolbar" and word in skip:  # "... to the cart": where it goes, not what to open
            role = None
        if role is not None:
            found.setdefault(word, role)
    if "side" in found.values():  # "the side menu": both words mean the one button
        found = {w: ("side" if w in ("menu", "side") else r) for w, r in found.items()}
    return found


def is_blank_icon(element: Element) -> bool:
    return element.cls == "Icon" and not element.content


def _top_bar_icons(screen: Screen) -> list[Element]:
    bars = [e for e in screen.walk() if e.cls == "UpperTaskBar" and e.box.y0 < 0.2 * screen.height]
    icons = [c for bar in bars for c in bar.walk() if is_blank_icon(c)]
    if not icons:  # no bar perceived: the icons in the top eighth
        icons = [e for e in screen.walk() if is_blank_icon(e) and e.box.center.y < 0.12 * screen.height]
    return icons


def toolbar_icons(screen: Screen, word: str) -> list[Element]:
    """Right-side top-bar icons: right to left (cart, bell and more sit at the end), but search
    first from the left of that group."""
    right = [e for e in _top_bar_icons(screen) if e.box.center.x > 0.4 * screen.width]
    right.sort(key=lambda e: -e.box.center.x)
    if word == stem("search"):
        right.reverse()
    return right


def side_icons(screen: Screen) -> list[Element]:
    left = [e for e in _top_bar_icons(screen) if e.box.center.x < 0.25 * screen.width]
    return sorted(left, key=lambda e: e.box.center.x)


def _in_bottom_bar(element: Element, screen: Screen) -> bool:
    return element.box.center.y > 0.9 * screen.height


def new_icons(screen: Screen) -> list[Element]:
    """A floating action button: a blank icon low on the right, above the navigation bar; then
    the top bar's right icons (a "+" or pencil often sits there)."""
    low = [e for e in screen.walk() if is_blank_icon(e) and e.box.center.x > 0.7 * screen.width
           and 0.55 * screen.height < e.box.center.y and not _in_bottom_bar(e, screen)]
    low.sort(key=lambda e: -e.box.area)
    return low + [e for e in toolbar_icons(screen, "") if e not in low]


def item_icons(item: Element) -> list[Element]:
    """The action icons of a list item, right-most (then lowest) first; an icon at the item's
    left edge with text beside it is an avatar, not an action."""
    icons = [e for e in item.walk() if is_blank_icon(e) and e is not item]
    texts = [e for e in item.walk() if e.text]
    if len(icons) > 1 and texts:
        leftmost = min(icons, key=lambda e: e.box.x0)
        if all(leftmost.box.x1 <= t.box.x0 + 4 for t in texts):
            icons.remove(leftmost)
    return sorted(icons, key=lambda e: (-e.box.center.x, -e.box.center.y))


def guesses(role: str, word: str, screen: Screen, item: Element | None = None) -> list[Element]:
    if role == "toolbar":
        return toolbar_icons(screen, word)
    if role == "side":
        return side_icons(screen)
    if role == "new":
        return new_icons(screen)
    if role == "item" and item is not None:
        return item_icons(item)
    return []
