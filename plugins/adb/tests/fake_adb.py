"""A FAKE `adb` executable for tests (the tests put it first on PATH under the name `adb`).

It is not Android's adb: it forwards its command line to fake_adb_server.py over the Unix socket in
$FAKE_ADB_SOCKET and prints that server's answer (stdout bytes, stderr, exit status) as adb would.
"""

import base64
import json
import os
import socket
import sys


def main() -> int:
    path = os.environ.get("FAKE_ADB_SOCKET", "")
    try:
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as connection:
            connection.connect(path)
            connection.sendall(json.dumps(sys.argv[1:]).encode() + b"\n")
            reply = json.loads(connection.makefile("rb").readline())
    except OSError:
        print(
            "* daemon not running; starting now at tcp:5037\nadb: cannot connect to daemon (FAKE adb: no server)",
            file=sys.stderr,
        )
        return 1
    sys.stdout.buffer.write(base64.b64decode(reply["stdout"]))
    if reply["stderr"]:
        print(reply["stderr"], file=sys.stderr)
    return int(reply["rc"])


if __name__ == "__main__":
    sys.exit(main())
