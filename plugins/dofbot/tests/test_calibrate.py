"""Calibration of the DOFBOT rig against FAKES: the servo bus records the arm's commands, and a fake
camera shows a white calibration page with a dark dot wherever the recorded stylus touched the glass
(through a screen-to-arm map the test knows). The fit must find that map again."""

import cv2
import numpy as np
from conftest import HEIGHT, WIDTH, true_arm_point
from fake_bus import FakeServoBus
from periguru_dofbot.arm import DofbotArm, Safety, ServoMap, servo_geometry
from periguru_dofbot.calibrate import calibrate

from periguru.rig.kinematics import forward
from periguru.rig.trajectory import Motion, Planner
from periguru.screen import Frame

GLASS_Z, TIP = 0.012, 0.004


class FakeTouchCamera:
    """A FAKE camera: the calibration page as the phone would draw it after the recorded touches."""

    def __init__(self, bus, geometry):
        self.bus, self.geometry = bus, geometry
        screen = [(0, 0), (WIDTH, 0), (WIDTH, HEIGHT), (0, HEIGHT)]
        self.arm_to_screen = cv2.getPerspectiveTransform(
            np.float32([true_arm_point(u, v) for u, v in screen]), np.float32(screen)
        )

    def capture(self):
        page = np.full((HEIGHT, WIDTH, 3), 255, np.uint8)
        for command in self.bus.commands:
            tip = forward(self.geometry, np.radians(np.array(command.angles[:5]) - 90.0)).tip
            if tip[2] <= GLASS_Z + TIP:  # the ball touches the glass
                u, v = cv2.perspectiveTransform(np.float32([[tip[:2]]]), self.arm_to_screen)[0, 0]
                cv2.circle(page, (int(round(u)), int(round(v))), 18, (17, 17, 17), -1)
        return Frame(page, source="fake")


class Identity:
    def rectify(self, frame):
        return frame.image


def test_calibration_finds_the_map_from_screen_pixels_to_the_arm():
    bus = FakeServoBus()
    servos = ServoMap()
    geometry = servo_geometry(servos)
    area = (0.11, 0.264, -0.0355, 0.0355)
    arm = DofbotArm(bus, geometry, servos, Safety(GLASS_Z, TIP, touch_area=(0.1, 0.275, -0.045, 0.045)), np.zeros(5))
    planner = Planner(geometry, GLASS_Z, TIP, Motion(press_depth=0.003))
    calibration = calibrate(arm, planner, FakeTouchCamera(bus, geometry), Identity(), area, grid=4)
    assert len(calibration.points) == 16 and calibration.residual_mm < 1.0
    for u, v in ((100, 100), (540, 1170), (1000, 2300)):
        assert np.hypot(*np.subtract(calibration.to_arm(u, v), true_arm_point(u, v))) < 0.0015
