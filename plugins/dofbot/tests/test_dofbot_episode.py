"""A whole episode through the `dofbot` actuator, with FAKES for the hardware: the servo bus
(fake_bus.py) turns the stylus's recorded motion into touches on a simulated phone (down when the
ball is pressed into the glass, moves, up when it lifts), and the camera is that phone's screenshot.
The heuristic's taps and scrolls go through calibration, trajectory planning, the safety checks and
the Arm_Lib protocol, and must solve the task."""

import numpy as np
import pytest
from conftest import HEIGHT, WIDTH, write_calibration
from fake_bus import FakeServoBus

from periguru.agent import Agent, AgentSettings
from periguru.assembly import build_stages
from periguru.rig.kinematics import ArmGeometry, forward
from periguru.session import Session
from periguru.sim.runtime.gestures import TouchEvent
from periguru.sim.tasks import get_task

GLASS_Z, TIP = 0.012, 0.004
GEOMETRY = ArmGeometry(lower=(-1.6,) * 5, upper=(1.6,) * 5)  # forward kinematics only


def screen_point(x: float, y: float) -> tuple[float, float]:
    """The inverse of conftest.true_arm_point."""
    return WIDTH / 2 - y / 0.071 * WIDTH, (0.264 - x) / 0.154 * HEIGHT


class FakeBusOnAPhone(FakeServoBus):
    """The FAKE bus, and a simulated phone under the FAKE stylus."""

    def __init__(self, phone):
        super().__init__()
        self.phone, self.down = phone, False

    def write(self, register, data):
        super().write(register, data)
        if register == 0x1D:
            tip = forward(GEOMETRY, np.radians(np.array(self.commands[-1].angles[:5]) - 90.0)).tip
            touching = tip[2] < GLASS_Z + TIP - 0.0005
            if touching or self.down:
                kind = "move" if touching and self.down else "down" if touching else "up"
                u, v = screen_point(tip[0], tip[1])
                self.phone.touch([TouchEvent(kind, u, v, self.clock + self.commands[-1].time_ms / 1000)])
                self.down = touching


@pytest.mark.slow
def test_the_heuristic_solves_a_task_through_the_arm(tmp_path, monkeypatch):
    import periguru_dofbot.bus
    from hydra import compose, initialize_config_module

    task = get_task("news.open_top_story")
    phone = task.new_phone()
    bus = FakeBusOnAPhone(phone)
    monkeypatch.setattr(periguru_dofbot.bus, "open_bus", lambda device="", address=0: bus)
    write_calibration(tmp_path)
    with initialize_config_module(config_module="periguru.conf", version_base="1.3"):
        cfg = compose(
            config_name="periguru", overrides=["+rig=dofbot", "camera.name=screenshot", "rectifier.name=identity"]
        )
    rig = {"calibration_dir": str(tmp_path), "stop_file": str(tmp_path / "STOP")}
    session = Session(run_dir=tmp_path, phone=phone, task=task, rig=rig)
    episode = Agent(build_stages(cfg, session), AgentSettings(max_steps=8)).run(task.instruction)
    assert episode.result == "finished" and task.is_solved(phone), [s.outcome.feedback for s in episode.steps]
    assert len(bus.commands) > 20 and not bus.down
