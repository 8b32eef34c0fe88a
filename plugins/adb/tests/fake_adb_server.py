"""A FAKE Android phone for tests: a small server on a Unix socket that holds one simulated phone
(periguru.sim) and answers the adb command lines `fake_adb.py` forwards to it, as adb and the
phone's shell would: `devices`, `shell wm size|wm density|input ...|settings get ...|am broadcast`,
`exec-out screencap -p`. The phone's state lives here between calls, so an episode through the
real adb plugin runs over the exact subprocess protocol. It is not adb and talks to no device.

Test controls (`adb fake-control ...`): `state SERIAL STATE` (device, unauthorized, offline, gone),
`lose-after N` (the phone disappears after N more screenshots), `status` (JSON: solved, commands).

    python fake_adb_server.py SOCKET --task news.open_top_story [--devices FAKE0001:device,...]
"""

from __future__ import annotations

import argparse
import base64
import io
import json
import shlex
import socketserver
import sys

from PIL import Image

from periguru.sim.runtime.gestures import long_press_events, swipe_events, tap_events
from periguru.sim.tasks import get_task

NO_DEVICE = "adb: no devices/emulators found"
UNAUTHORIZED = (
    "adb: device unauthorized.\nThis adb server's $ADB_VENDOR_KEYS is not set\n"
    "Try 'adb kill-server' if that seems wrong.\nOtherwise check for a confirmation dialog on your device."
)
KEYCODES = {"4": "KEYCODE_BACK", "3": "KEYCODE_HOME", "66": "KEYCODE_ENTER", "67": "KEYCODE_DEL", "61": "KEYCODE_TAB"}


class FakePhoneOverAdb:
    def __init__(self, task_id: str, devices: dict[str, str], input_method: str):
        self.task = get_task(task_id)
        self.phone = self.task.new_phone()
        self.devices = devices
        self.input_method = input_method
        self.lose_after: int | None = None
        self.commands: list[list[str]] = []

    # ------------------------------------------------------------------ adb itself
    def answer(self, argv: list[str]) -> tuple[int, bytes, str]:
        if argv[:1] == ["fake-control"]:
            return self.control(argv[1:])
        self.commands.append(argv)
        serial = ""
        while argv and argv[0] in ("-s", "-d", "-e"):
            serial, argv = (argv[1], argv[2:]) if argv[0] == "-s" else (serial, argv[1:])
        if not argv:
            return 1, b"", "adb: usage: no command"
        if argv[0] == "devices":
            listing = "".join(f"{s}\t{state}\n" for s, state in self.devices.items())
            return 0, f"List of devices attached\n{listing}\n".encode(), ""
        if argv[0] == "version":
            return 0, b"Android Debug Bridge version 1.0.41 (FAKE, periguru tests)\n", ""
        problem = self.device_problem(serial)
        if problem:
            return 1, b"", problem
        if argv[0] == "exec-out" and argv[1:] == ["screencap", "-p"]:
            if self.lose_after is not None:
                if self.lose_after <= 0:
                    self.devices.clear()
                    return 1, b"", NO_DEVICE
                self.lose_after -= 1
            picture = io.BytesIO()
            Image.fromarray(self.phone.screenshot()).save(picture, format="PNG")
            return 0, picture.getvalue(), ""
        if argv[0] == "shell":
            return self.shell(shlex.split(" ".join(argv[1:])))
        return 1, b"", f"adb: unknown command {argv[0]}"

    def device_problem(self, serial: str) -> str:
        if not self.devices:
            return NO_DEVICE
        if serial and serial not in self.devices:
            return f"adb: device '{serial}' not found"
        if not serial and len(self.devices) > 1:
            return "adb: more than one device/emulator"
        state = self.devices[serial or next(iter(self.devices))]
        return {"device": "", "unauthorized": UNAUTHORIZED, "offline": "adb: device offline"}.get(
            state, f"adb: device state {state}"
        )

    # ------------------------------------------------------------------ the phone's shell
    def shell(self, words: list[str]) -> tuple[int, bytes, str]:
        phone = self.phone
        if words == ["wm", "size"]:
            return 0, f"Physical size: {phone.width}x{phone.height}\n".encode(), ""
        if words == ["wm", "density"]:
            return 0, f"Physical density: {round(phone.dp * 160)}\n".encode(), ""
        if words == ["settings", "get", "secure", "default_input_method"]:
            return 0, f"{self.input_method}\n".encode(), ""
        if words[:2] == ["input", "tap"] and len(words) == 4:
            phone.touch(tap_events(float(words[2]), float(words[3])))
            return 0, b"", ""
        if words[:2] == ["input", "swipe"] and len(words) in (6, 7):
            x0, y0, x1, y1 = (float(w) for w in words[2:6])
            seconds = int(words[6]) / 1000 if len(words) == 7 else 0.3
            still = (x0, y0) == (x1, y1)
            phone.touch(long_press_events(x0, y0, hold=seconds) if still else swipe_events(x0, y0, x1, y1, seconds))
            return 0, b"", ""
        if words[:2] == ["input", "text"] and len(words) == 3:
            self.type_keys(words[2].replace("%s", " "))
            return 0, b"", ""
        if words[:2] == ["input", "keyevent"] and len(words) == 3:
            key = KEYCODES.get(words[2], words[2])
            if key == "KEYCODE_BACK":
                phone.back()
            elif key == "KEYCODE_HOME":
                phone.home()
            elif key in ("KEYCODE_ENTER", "KEYCODE_DEL"):
                phone.press_key("enter" if key == "KEYCODE_ENTER" else "backspace")
            return 0, b"", ""
        if words[:4] == ["am", "broadcast", "-a", "ADB_INPUT_B64"] and self.input_method.startswith(
            "com.android.adbkeyboard"
        ):
            self.type_keys(base64.b64decode(words[-1]).decode())
            return 0, b"Broadcasting: Intent { act=ADB_INPUT_B64 }\nBroadcast completed: result=0\n", ""
        return 127, b"", f"/system/bin/sh: {' '.join(words)}: inaccessible or not found"

    def type_keys(self, text: str) -> None:
        """As Android's key injection does: every character into the focused field, shift included."""
        for char in text:
            if char == " ":
                self.phone.press_key("space")
                continue
            if char.isalpha() and char.isupper() != self.phone.keyboard_shift:
                self.phone.press_key("shift")
            self.phone.press_key(char)

    # ------------------------------------------------------------------ test controls
    def control(self, words: list[str]) -> tuple[int, bytes, str]:
        if words[:1] == ["state"]:
            if words[2] == "gone":
                self.devices.pop(words[1], None)
            else:
                self.devices[words[1]] = words[2]
        elif words[:1] == ["lose-after"]:
            self.lose_after = int(words[1])
        elif words[:1] == ["status"]:
            status = {
                "solved": self.task.is_solved(self.phone),
                "screen": self.phone.screen_name,
                "state": {k: v for k, v in self.phone.state.items() if isinstance(v, (str, int, float, bool))},
                "commands": self.commands,
            }
            return 0, json.dumps(status).encode(), ""
        else:
            return 1, b"", f"fake-control: unknown {words}"
        return 0, b"ok\n", ""


def serve(socket_path: str, fake: FakePhoneOverAdb) -> None:
    class Handler(socketserver.StreamRequestHandler):
        def handle(self) -> None:
            argv = json.loads(self.rfile.readline())
            try:
                rc, out, err = fake.answer(argv)
            except Exception as error:  # a fake's bug shows in the test, not as a hang
                rc, out, err = 99, b"", f"fake adb server error: {error!r}"
            reply = {"rc": rc, "stdout": base64.b64encode(out).decode(), "stderr": err}
            self.wfile.write(json.dumps(reply).encode() + b"\n")

    with socketserver.UnixStreamServer(socket_path, Handler) as server:
        print("ready", flush=True)
        server.serve_forever()


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("socket")
    parser.add_argument("--task", default="news.open_top_story")
    parser.add_argument("--devices", default="FAKE0001:device")
    parser.add_argument("--input-method", default="com.google.android.inputmethod.latin/.LatinIME")
    args = parser.parse_args()
    devices = dict(item.split(":") for item in args.devices.split(",") if item)
    serve(args.socket, FakePhoneOverAdb(args.task, devices, args.input_method))


if __name__ == "__main__":
    sys.exit(main())
