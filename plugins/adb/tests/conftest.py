"""Fixtures: a FAKE adb on PATH, backed by a simulated phone in a server process (see fake_adb.py)."""

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

HERE = Path(__file__).parent


class FakeAdb:
    """The fake's server and the `adb` wrapper on PATH; `control(...)` drives the test controls."""

    def __init__(self, tmp_path: Path, task: str, devices: str, input_method: str = ""):
        self.bin = tmp_path / "bin"
        self.bin.mkdir()
        self.socket = str(Path(tempfile.mkdtemp(prefix="fadb")) / "s")  # short: a socket path has ~100 chars
        adb = self.bin / "adb"
        adb.write_text(
            f"#!{sys.executable}\n# FAKE adb (periguru tests): see fake_adb.py\n"
            f"import runpy, sys\nsys.argv[0] = 'adb'\nrunpy.run_path({str(HERE / 'fake_adb.py')!r}, "
            "run_name='__main__')\n"
        )
        adb.chmod(0o755)
        command = [sys.executable, str(HERE / "fake_adb_server.py"), self.socket, "--task", task, "--devices", devices]
        if input_method:
            command += ["--input-method", input_method]
        self.server = subprocess.Popen(command, stdout=subprocess.PIPE, text=True)
        assert self.server.stdout.readline().strip() == "ready"
        self.env = {**os.environ, "PATH": f"{self.bin}{os.pathsep}{os.environ['PATH']}", "FAKE_ADB_SOCKET": self.socket}

    def adb(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run(["adb", *args], env=self.env, capture_output=True)

    def control(self, *args: str) -> str:
        done = self.adb("fake-control", *args)
        assert done.returncode == 0, done.stderr
        return done.stdout.decode()

    def status(self) -> dict:
        return json.loads(self.control("status"))

    def close(self) -> None:
        self.server.terminate()
        self.server.wait(timeout=10)


@pytest.fixture
def fake_adb(tmp_path, monkeypatch):
    """Start a FAKE adb (one phone, FAKE0001, authorised) on the task news.open_top_story; the
    fixture's `start(task=, devices=)` restarts it otherwise. PATH points at it for the test."""
    fakes = []

    def start(task: str = "news.open_top_story", devices: str = "FAKE0001:device", input_method: str = ""):
        folder = tmp_path / f"fake{len(fakes)}"
        folder.mkdir()
        fake = FakeAdb(folder, task, devices, input_method)
        fakes.append(fake)
        monkeypatch.setenv("PATH", fake.env["PATH"])
        monkeypatch.setenv("FAKE_ADB_SOCKET", fake.socket)
        monkeypatch.delenv("ANDROID_SERIAL", raising=False)
        return fake

    yield start
    for fake in fakes:
        fake.close()
