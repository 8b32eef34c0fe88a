"""What a user sees when the phone cannot be used: one line that says what to check (here against
a FAKE adb backed by the simulated phone, see fake_adb.py)."""

import os
import shutil
import subprocess
import sys

import pytest
from periguru_adb.device import AdbDevice, AdbError, DeviceLostError

PERIGURU = shutil.which("periguru")


def periguru_error(env, tmp_path):
    done = subprocess.run(
        [PERIGURU, "+rig=adb", f"hydra.run.dir={tmp_path / 'run'}", "task.instruction=Open the news"],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 2, done.stdout + done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("periguru: error: "), done.stderr
    return lines[0]


@pytest.mark.slow
def test_an_unplugged_phone_is_one_line_that_says_to_plug_it_in(fake_adb, tmp_path):
    fake = fake_adb(devices="")
    line = periguru_error(fake.env, tmp_path)
    assert "no Android phone is connected" in line and "USB debugging" in line and "adb devices" in line


@pytest.mark.slow
def test_an_unauthorized_phone_is_one_line_that_says_to_allow_it(fake_adb, tmp_path):
    fake = fake_adb(devices="R58M123:unauthorized")
    line = periguru_error(fake.env, tmp_path)
    assert "R58M123 has not allowed this computer" in line and "Allow USB debugging" in line


@pytest.mark.slow
def test_adb_not_installed_is_one_line_that_says_what_to_install(tmp_path):
    python_only = os.path.dirname(sys.executable)
    assert shutil.which("adb", path=python_only) is None
    line = periguru_error({**os.environ, "PATH": python_only}, tmp_path)
    assert "adb is not installed or not on PATH" in line and "platform-tools" in line


@pytest.mark.parametrize(
    "devices, serial, says",
    [
        ("R58M123:offline", "", "is offline: replug the cable"),
        ("A1:device,B2:device", "", "several phones are connected (A1, B2): pick one with rig.serial"),
        ("A1:device", "ZZ9", "no phone with serial 'ZZ9' is connected (connected: A1)"),
    ],
)
@pytest.mark.slow
def test_other_device_problems_say_what_to_check(fake_adb, devices, serial, says):
    fake_adb(devices=devices)
    with pytest.raises(AdbError) as error:
        AdbDevice(serial=serial)
    assert says in str(error.value) and "\n" not in str(error.value)


@pytest.mark.slow
def test_the_phone_is_chosen_by_serial_and_its_size_and_density_are_read(fake_adb):
    fake_adb(devices="A1:device,FAKE0001:device")
    device = AdbDevice(serial="FAKE0001")
    assert (device.serial, device.screen.width, device.screen.height) == ("FAKE0001", 1080, 2340)
    assert device.screen.density > 160
    assert device.screencap_png().startswith(b"\x89PNG")


@pytest.mark.slow
def test_a_phone_that_goes_away_raises_device_lost(fake_adb):
    fake = fake_adb()
    device = AdbDevice()
    fake.control("state", "FAKE0001", "offline")
    with pytest.raises(DeviceLostError, match="lost the phone FAKE0001 over adb .*device offline"):
        device.shell("input tap 1 1")
