"""Where an icon-only button usually sits, for the heuristic backend.

With no icon labeller, a cart, bell, heart or hamburger is an `Icon` that says nothing. Apps put
them in the same few places: screen-level actions (search, cart, notifications, settings, more) at
the right of the top bar, the side menu (or back) at its left, "new ..." on a floating button
at the bottom right, and per-item actions (like, bookmark, share, delete) inside the item. This
module turns the task's words into such a role and lists the icons that fit it, best guess first:
an icon whose label names the task's word, then the unlabelled ones, then those whose label names
another action of the same role (a pencil for "new", a heart for "wishlist").
"""

from __future__ import annotations

import re

from ..elements import Element
from ..screen import Screen
from .task_words import expand, stem, words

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
# role -> every word (and icon name) that means one of its actions
_ROLE_MEANINGS = {role: set().union(*(expand(stem(w)) for w in ws.split())) for role, ws in ROLE_WORDS.items()}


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


def label_says(element: Element, word: str) -> bool:
    """Whether an icon's label names the word or one of its synonyms ("favorite border" for like)."""
    return bool(element.label) and bool(expand(word) & set(words(element.label)))


def _fit(element: Element, word: str, role: str) -> int | None:
    """How well an icon fits a guess: 0 its label names the word, 1 unlabelled, 2 its label names
    another action of the role; None: not a candidate (it says something else)."""
    if element.cls != "Icon" or element.text:
        return None
    if not element.label:
        return 1
    if label_says(element, word):
        return 0
    return 2 if set(words(element.label)) & _ROLE_MEANINGS.get(role, set()) else None


def _ranked(icons: list[Element], word: str, role: str) -> list[Element]:
    """The icons that fit, best fit first, keeping their order within each fit."""
    fits = [(fit, i, e) for i, e in enumerate(icons) if (fit := _fit(e, word, role)) is not None]
    return [e for _, _, e in sorted(fits, key=lambda f: f[:2])]


def _top_bar_icons(screen: Screen) -> list[Element]:
    bars = [e for e in screen.walk() if e.cls == "UpperTaskBar" and e.box.y0 < 0.2 * screen.height]
    icons = [c for bar in bars for c in bar.walk() if c.cls == "Icon"]
    if not icons:  # no bar perceived: the icons in the top eighth
        icons = [e for e in screen.walk() if e.cls == "Icon" and e.box.center.y < 0.12 * screen.height]
    return icons


def toolbar_icons(screen: Screen, word: str, role: str = "toolbar") -> list[Element]:
    """Right-side top-bar icons: right to left (cart, bell and more sit at the end), but search
    first from the left of that group."""
    right = [e for e in _top_bar_icons(screen) if e.box.center.x > 0.4 * screen.width]
    right.sort(key=lambda e: -e.box.center.x)
    if word == stem("search"):
        right.reverse()
    return _ranked(right, word, role)


def side_icons(screen: Screen, word: str = "") -> list[Element]:
    left = [e for e in _top_bar_icons(screen) if e.box.center.x < 0.25 * screen.width]
    return _ranked(sorted(left, key=lambda e: e.box.center.x), word, "side")


def _in_bottom_bar(element: Element, screen: Screen) -> bool:
    return element.box.center.y > 0.9 * screen.height


def new_icons(screen: Screen, word: str = "") -> list[Element]:
    """A floating action button: an icon low on the right, above the navigation bar; then the top
    bar's right icons (a "+" or pencil often sits there)."""
    low = [
        e
        for e in screen.walk()
        if e.cls == "Icon"
        and e.box.center.x > 0.7 * screen.width
        and 0.55 * screen.height < e.box.center.y
        and not _in_bottom_bar(e, screen)
    ]
    low = _ranked(sorted(low, key=lambda e: -e.box.area), word, "new")
    return low + [e for e in toolbar_icons(screen, word, "new") if e not in low]


def item_icons(item: Element, word: str = "") -> list[Element]:
    """The action icons of a list item for the word, right-most (then lowest) first; an icon at the
    item's left edge with text beside it is an avatar, not an action."""
    icons = [e for e in item.walk() if e.cls == "Icon" and e is not item]
    texts = [e for e in item.walk() if e.text and e.cls != "Icon"]
    if len(icons) > 1 and texts:
        leftmost = min(icons, key=lambda e: e.box.x0)
        if all(leftmost.box.x1 <= t.box.x0 + 4 for t in texts):
            icons.remove(leftmost)
    return _ranked(sorted(icons, key=lambda e: (-e.box.center.x, -e.box.center.y)), word, "item")


def guesses(role: str, word: str, screen: Screen, item: Element | None = None) -> list[Element]:
    if role == "toolbar":
        return toolbar_icons(screen, word)
    if role == "side":
        return side_icons(screen, word)
    if role == "new":
        return new_icons(screen, word)
    if role == "item" and item is not None:
        return item_icons(item, word)
    return []
