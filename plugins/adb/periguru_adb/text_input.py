"""Typing over adb: `input text` sends printable ASCII only, reads `%s` as a space and runs in the
phone's shell, so the text is cut into pieces, each sent the way it can be:

- printable ASCII: `input text '<text with spaces as %s>'` (quoted for the phone's shell; a `%`
  that a `s` follows is sent on its own so that it stays a percent sign);
- a newline: `input keyevent KEYCODE_ENTER`; a tab: `KEYCODE_TAB`;
- anything else (accents, other scripts, emoji): the ADBKeyBoard input method's broadcast
  (`am broadcast -a ADB_INPUT_B64 --es msg <base64>`) when that keyboard is the phone's current
  input method, else the piece cannot be sent and the actuator says so.
"""

from __future__ import annotations

import base64
import shlex
from dataclasses import dataclass

ADB_KEYBOARD = "com.android.adbkeyboard/.AdbIME"
KEYS = {"\n": "KEYCODE_ENTER", "\t": "KEYCODE_TAB"}


@dataclass(frozen=True)
class Piece:
    kind: str  # "text" (input text), "key" (input keyevent) or "unicode" (ADBKeyBoard)
    value: str


def is_plain(char: str) -> bool:
    return " " <= char <= "~"


def split_text(text: str) -> list[Piece]:
    pieces: list[Piece] = []
    for char in text:
        kind = "key" if char in KEYS else "text" if is_plain(char) else "unicode"
        if (
            pieces
            and pieces[-1].kind == kind != "key"
            and not (kind == "text" and pieces[-1].value.endswith("%") and char == "s")
        ):
            pieces[-1] = Piece(kind, pieces[-1].value + char)
        else:
            pieces.append(Piece(kind, char))
    return pieces


def input_text_command(text: str) -> str:
    """The phone-shell line that types `text` (printable ASCII, no `%s` inside)."""
    return "input text " + shlex.quote(text.replace(" ", "%s"))


def shell_commands(text: str, unicode_ok: bool) -> list[str] | str:
    """The phone-shell lines that type `text`, or the characters that cannot be sent (a str)."""
    commands = []
    for piece in split_text(text):
        if piece.kind == "text":
            commands.append(input_text_command(piece.value))
        elif piece.kind == "key":
            commands.append(f"input keyevent {KEYS[piece.value]}")
        elif unicode_ok:
            encoded = base64.b64encode(piece.value.encode()).decode()
            commands.append(f"am broadcast -a ADB_INPUT_B64 --es msg {encoded}")
        else:
            return piece.value
    return commands
