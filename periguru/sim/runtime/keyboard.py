"""The soft keyboard's layout, shared by the simulated phone (which draws it and maps touches to
keys) and the actuators (which plan the taps that type a text).

Two pages: letters (shift is one-shot) and symbols ("?123" opens it, "ABC" goes back).
"""

from __future__ import annotations

from dataclasses import dataclass

from ...geometry import Box

LETTER_ROWS = ("qwertyuiop", "asdfghjkl", "zxcvbnm")
SYMBOL_ROWS = ("1234567890", "@#$_&-+()/", "*\"':;!?")
SPECIAL = {
    "shift": "shift",
    "backspace": "backspace",
    "symbols": "?123",
    "letters": "ABC",
    "space": "space",
    "enter": "enter",
    ",": ",",
    ".": ".",
    "%": "%",
}
ROW_DP = 56.0
TOP_PAD_DP = 8.0
BOTTOM_PAD_DP = 8.0
SIDE_PAD_DP = 3.0
GAP_DP = 3.0


@dataclass(frozen=True)
class Key:
    code: str  # the character typed, or shift / backspace / symbols / letters / space / enter
    label: str  # what the key shows
    box: Box  # the key's touch area in screen pixels

    @property
    def is_char(self) -> bool:
        return len(self.code) == 1


def keyboard_height(dp: float) -> float:
    return round((TOP_PAD_DP + 4 * ROW_DP + BOTTOM_PAD_DP) * dp)


def keyboard_keys(width: float, top: float, dp: float, page: str = "letters", shift: bool = False) -> list[Key]:
    """Every key of a page, for a keyboard of `width` pixels whose top edge is at `top`."""
    unit = (width - 2 * SIDE_PAD_DP * dp) / 10.0
    keys: list[Key] = []

    def row_keys(index: int, items: list[tuple[str, str, float]], offset_units: float = 0.0):
        y0 = top + (TOP_PAD_DP + index * ROW_DP) * dp
        x = SIDE_PAD_DP * dp + offset_units * unit
        for code, label, units in items:
            keys.append(Key(code, label, Box(x, y0, x + units * unit, y0 + ROW_DP * dp)))
            x += units * unit

    if page == "symbols":
        rows = SYMBOL_ROWS
        row_keys(0, [(c, c, 1.0) for c in rows[0]])
        row_keys(1, [(c, c, 1.0) for c in rows[1]])
        row_keys(2, [("%", "%", 1.5)] + [(c, c, 1.0) for c in rows[2]] + [("backspace", "⌫", 1.5)])
        row_keys(
            3, [("letters", "ABC", 1.5), (",", ",", 1.0), ("space", "", 5.0), (".", ".", 1.0), ("enter", "⏎", 1.5)]
        )
    else:
        case = str.upper if shift else str.lower
        row_keys(0, [(case(c), case(c), 1.0) for c in LETTER_ROWS[0]])
        row_keys(1, [(case(c), case(c), 1.0) for c in LETTER_ROWS[1]], offset_units=0.5)
        row_keys(
            2, [("shift", "⇧", 1.5)] + [(case(c), case(c), 1.0) for c in LETTER_ROWS[2]] + [("backspace", "⌫", 1.5)]
        )
        row_keys(
            3, [("symbols", "?123", 1.5), (",", ",", 1.0), ("space", "", 5.0), (".", ".", 1.0), ("enter", "⏎", 1.5)]
        )
    return keys


def page_of(char: str) -> str | None:
    """The page a character is typed from: 'letters', 'symbols', 'both' (space , .) or None."""
    if char in " ,.":
        return "both"
    if char.isascii() and char.isalpha():
        return "letters"
    if any(char in row for row in SYMBOL_ROWS) or char == "%":
        return "symbols"
    return None


def plan_typing(text: str, page: str = "letters", shift: bool = False) -> list[str]:
    """The key codes to tap, in order, to type `text` from the given keyboard state.

    Raises ValueError naming the first character that has no key.
    """
    codes: list[str] = []
    for char in text:
        where = page_of(char) if char != "\n" else "both"
        if where is None:
            raise ValueError(f"the keyboard has no key for {char!r}")
        if char == "\n":
            codes.append("enter")
            continue
        if where == "letters" and page != "letters":
            codes.append("letters")
            page, shift = "letters", False
        if where == "symbols" and page != "symbols":
            codes.append("symbols")
            page, shift = "symbols", False
        if where == "letters":
            if char.isupper() != shift:
                codes.append("shift")
                shift = not shift
            codes.append(char.lower() if not char.isupper() else char)
            shift = False if char.isupper() else shift
        else:
            codes.append("space" if char == " " else char)
    return codes


def find_key(keys: list[Key], code: str) -> Key | None:
    """The key that types `code` (letters match either case)."""
    for key in keys:
        if key.code == code or (key.is_char and len(code) == 1 and key.code.lower() == code.lower() and code.isalpha()):
            return key
    return None
