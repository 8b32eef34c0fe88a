"""How text is cut and escaped for `adb shell input text`, checked against a POSIX shell's reading."""

import shlex

from periguru_adb.text_input import shell_commands, split_text


def typed_by(commands: list[str]) -> str:
    """What Android types for these lines: the phone's sh splits the words, input reads %s as a space."""
    text = ""
    for line in commands:
        words = shlex.split(line)
        if words[:2] == ["input", "text"]:
            text += words[2].replace("%s", " ")
        elif words == ["input", "keyevent", "KEYCODE_ENTER"]:
            text += "\n"
    return text


def test_spaces_and_shell_characters_survive_the_phone_shell():
    text = 'Meet at 5 o\'clock; bring $HOME & "snacks" (2 > 1) `now` \\ | *'
    commands = shell_commands(text, unicode_ok=False)
    assert len(commands) == 1 and typed_by(commands) == text


def test_a_percent_before_s_is_sent_on_its_own_so_it_stays_a_percent():
    text = "100%sure and 50% off"
    assert typed_by(shell_commands(text, unicode_ok=False)) == text


def test_newlines_become_enter_keys():
    assert shell_commands("a\nb", unicode_ok=False) == ["input text a", "input keyevent KEYCODE_ENTER", "input text b"]


def test_characters_input_text_cannot_send_need_the_adb_keyboard():
    assert shell_commands("café", unicode_ok=False) == "é"
    commands = shell_commands("café ☕", unicode_ok=True)
    assert [c.split()[0] for c in commands] == ["input", "am", "input", "am"]
    assert [p.kind for p in split_text("café ☕")] == ["text", "unicode", "text", "unicode"]
