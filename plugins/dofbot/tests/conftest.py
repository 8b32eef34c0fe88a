"""A DOFBOT actuator on a FAKE servo bus (fake_bus.py), with a calibration file whose true map from
screen pixels to the arm's frame the tests know."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))

from fake_bus import FakeServoBus

from periguru.rig.calibration import calibration_path, new_calibration
from periguru.session import Session

WIDTH, HEIGHT = 1080, 2340


def true_arm_point(u: float, v: float) -> tuple[float, float]:
    """Where a screen pixel lies in the arm's frame: the phone's top edge 26.4 cm out, its left edge to the left."""
    return 0.264 - v / HEIGHT * 0.154, (WIDTH / 2 - u) / WIDTH * 0.071


def write_calibration(folder: Path, arm_id: str = "dofbot") -> Path:
    screen = [(u, v) for u in np.linspace(100, 980, 4) for v in np.linspace(200, 2140, 4)]
    calibration = new_calibration(screen, [true_arm_point(u, v) for u, v in screen], (WIDTH, HEIGHT), arm_id)
    return calibration.save(calibration_path(arm_id, folder))


@pytest.fixture
def fake_rig(tmp_path, monkeypatch):
    """make(**rig) -> (actuator, bus): the `dofbot` actuator built as a run builds it, on a FAKE bus."""
    import periguru_dofbot.bus

    from periguru.plugins import get_registry

    write_calibration(tmp_path)
    buses = []

    def fake_open_bus(device="/dev/i2c-1", address=0x15):
        buses.append(FakeServoBus())
        return buses[-1]

    monkeypatch.setattr(periguru_dofbot.bus, "open_bus", fake_open_bus)

    def make(**rig):
        settings = {"calibration_dir": str(tmp_path), "stop_file": str(tmp_path / "STOP"), **rig}
        session = Session(run_dir=tmp_path, rig=settings)
        actuator = get_registry().create("actuator", {"name": "dofbot"}, session)
        return actuator, buses[-1]

    return make
