"""The rig object the camera and the actuator share: one MuJoCo scene (phone, plate, arm, camera), its
physics and its renderer. Built once per running Session (`rig_of(session)`).

    rig = MujocoRig(Phone("news"), RigSettings())        # or rig_of(session)
    frame = rig.capture()                                 # parks the arm out of view first
    log = rig.tap(*rig.nominal_screen_to_arm(540, 1200))  # arm-frame metres; returns the TouchLog
"""

from __future__ import annotations

import math
import time
import weakref

import mujoco
import numpy as np

from periguru.errors import PluginError
from periguru.rig.kinematics import forward
from periguru.rig.trajectory import Planner, Trajectory
from periguru.screen import Frame

from .arm_model import ARM_GROUP, JOINT_NAMES, TIP_GEOM
from .contact_touch import GlassSensor, TouchLog
from .optics import Sensor
from .scene import CAMERA, GLASS_GEOM, SCREEN_TEXTURE, build_model
from .servos import ServoErrors
from .settings import GLASS_Z, RigSettings
from .textures import TextureSlot

SHARED_KEY = "periguru_mujoco.rig"
SETTLE_S = 0.08  # physics time after a motion for the servos to come to rest


class MujocoRig:
    def __init__(self, phone, settings: RigSettings | None = None, seed: int | None = None):
        if phone is None or not hasattr(phone, "screenshot"):
            raise PluginError(
                "the mujoco rig shows a simulated phone and this run has none: run a simulated task (task.id=...)"
            )
        self.phone = phone
        self.settings = settings or RigSettings()
        self.seed = self.settings.seed if seed is None else seed
        self.case = self.settings.case(phone.width, phone.height)
        scale = self.settings.texture_scale
        texture = (max(16, round(phone.width * scale)), max(16, round(phone.height * scale)))
        self.model = build_model(self.settings, self.case, texture)
        self.data = mujoco.MjData(self.model)
        arm = self.settings.arm
        self.geometry = arm.geometry()
        self.nominal_base = arm.nominal()
        self.planner = Planner(self.geometry, GLASS_Z, arm.tip_radius, arm.motion())
        self.servos = ServoErrors(len(JOINT_NAMES), arm.repeatability_deg, arm.backlash_deg, seed=self.seed)
        self.qpos_index = [
            int(self.model.jnt_qposadr[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, n)])
            for n in JOINT_NAMES
        ]
        self.park_q = np.clip(np.array(arm.park_angles()), self.geometry.lower, self.geometry.upper)
        self.command = self.park_q.copy()  # what the servos were last told (without their errors)
        self.data.qpos[self.qpos_index] = self.park_q
        self.data.ctrl[:] = self.park_q
        self.parked = True
        mujoco.mj_forward(self.model, self.data)
        self.sensor = GlassSensor(
            self.model, self._geom(TIP_GEOM), self._geom(GLASS_GEOM), glass_to_screen(self.case), arm.touch_force
        )
        camera = self.settings.camera
        self.renderer = mujoco.Renderer(self.model, camera.height, camera.width)
        self._finalizer = weakref.finalize(self, self.renderer.close)
        self.screen_texture = TextureSlot(self.model, SCREEN_TEXTURE)
        self.shown_version: object = None
        self.optics = Sensor(camera, self.settings.light, seed=self.seed)
        self.camera_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, CAMERA)
        self.timings: dict[str, float] = {}

    def _geom(self, name: str) -> int:
        return int(mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, name))

    # ------------------------------------------------------------------ geometry of the screen
    def world_to_screen(self, point) -> tuple[float, float]:
        """A world point on the glass in the phone's screen pixels (the ground truth of the scene)."""
        return glass_to_screen(self.case)(point)

    def screen_to_world(self, u: float, v: float) -> np.ndarray:
        w_mm, h_mm = self.case.screen_width_mm, self.case.screen_height_mm
        return np.array(
            [(u / self.phone.width - 0.5) * w_mm / 1000, (0.5 - v / self.phone.height) * h_mm / 1000, GLASS_Z]
        )

    def nominal_screen_to_arm(self, u: float, v: float) -> tuple[float, float]:
        """Where a screen pixel is in the arm's frame *if* the arm stood at its nominal base: what one
        would tap before calibration (the real base is off by the configured offset)."""
        p = self.nominal_base.to_arm(self.screen_to_world(u, v))
        return float(p[0]), float(p[1])

    def true_screen_to_arm(self, u: float, v: float) -> tuple[float, float]:
        """The same through the arm's true base (ground truth, for tests and benchmarks only)."""
        p = self.settings.arm.true_base().to_arm(self.screen_to_world(u, v))
        return float(p[0]), float(p[1])

    def show(self, phone) -> None:
        """Put another phone (of the same size) on the glass; the next frame shows it."""
        if (phone.width, phone.height) != (self.phone.width, self.phone.height):
            raise PluginError(
                f"the rig was built for a {self.phone.width}x{self.phone.height} screen, not "
                f"{phone.width}x{phone.height}: build another rig"
            )
        self.phone, self.shown_version = phone, None

    def tip_world(self) -> np.ndarray:
        return np.array(self.data.geom_xpos[self.sensor.tip])

    # ------------------------------------------------------------------ the camera
    def sync_screen(self) -> None:
        """Re-upload the screen texture when the phone has redrawn since the last upload."""
        version = getattr(self.phone, "version", None)
        if version is not None and version == self.shown_version:
            return
        self.screen_texture.write(self.phone.screenshot())
        self.screen_texture.upload(self.renderer)
        self.shown_version = version

    def render(self, hide_arm: bool = False, segmentation: bool = False) -> np.ndarray:
        """The camera's view before the sensor's imperfections (RGB, or geom ids with segmentation)."""
        self.sync_screen()
        option = mujoco.MjvOption()
        if hide_arm:
            option.geomgroup[ARM_GROUP] = 0
        if segmentation:
            self.renderer.enable_segmentation_rendering()
        try:
            self.renderer.update_scene(self.data, self.camera_id, option)
            image = self.renderer.render()
        finally:
            if segmentation:
                self.renderer.disable_segmentation_rendering()
        return image

    def capture(self) -> Frame:
        """A camera frame with the arm parked out of the view."""
        started = time.perf_counter()
        self.park()
        parked = time.perf_counter()
        image = self.optics.develop(self.render())
        done = time.perf_counter()
        self.timings = {"park_ms": (parked - started) * 1000, "render_ms": (done - parked) * 1000}
        return Frame(image, source="mujoco", timestamp=float(self.data.time))

    # ------------------------------------------------------------------ the arm
    def joint_angles(self) -> np.ndarray:
        return np.array(self.data.qpos[self.qpos_index])

    def run(self, trajectory: Trajectory) -> TouchLog:
        """Play a trajectory on the servos (with their errors) through the physics; touches on the glass
        go to the phone as they happen, in simulation time."""
        actual = self.servos.perturb(trajectory)
        log = TouchLog()
        start = float(self.data.time)
        dt = self.model.opt.timestep
        steps = math.ceil((trajectory.duration + SETTLE_S) / dt)
        lower, upper = self.geometry.lower, self.geometry.upper
        deliver = self._deliver
        for _ in range(steps):
            self.data.ctrl[:] = np.clip(actual.at(float(self.data.time) - start), lower, upper)
            mujoco.mj_step(self.model, self.data)
            self.sensor.step(self.data, log, deliver)
        self.sensor.release(self.data, log, deliver)
        self.command = trajectory.end.copy()
        return log

    def _deliver(self, event) -> None:
        self.phone.touch([event])

    def park(self) -> TouchLog | None:
        if self.parked:
            return None
        log = self.run(self.planner.move(self.command, self.park_q))
        self.parked = True
        return log

    def tap(self, x: float, y: float, hold: float | None = None) -> TouchLog:
        """Press the glass at (x, y) in the arm's frame (metres) and lift to hover. Raises
        kinematics.UnreachableError before moving when the arm cannot get there."""
        hold = self.planner.motion.tap_hold if hold is None else hold
        trajectory = self.planner.press(self.command, x, y, hold)
        self.parked = False
        return self.run(trajectory)

    def long_press(self, x: float, y: float) -> TouchLog:
        return self.tap(x, y, self.planner.motion.long_press_hold)

    def swipe(self, start: tuple[float, float], end: tuple[float, float]) -> TouchLog:
        trajectory = self.planner.swipe(self.command, start, end)
        self.parked = False
        return self.run(trajectory)

    def stylus_pose(self):
        """The kinematic model's idea of where the tip is now (arm frame)."""
        return forward(self.geometry, self.joint_angles())

    def close(self) -> None:
        self._finalizer()


def glass_to_screen(case):
    """World point on the glass -> screen pixels, for this phone case (a function that holds no rig)."""
    w_mm, h_mm, w_px, h_px = case.screen_width_mm, case.screen_height_mm, case.screen_width_px, case.screen_height_px

    def mapping(point) -> tuple[float, float]:
        return (float(point[0]) * 1000 / w_mm + 0.5) * w_px, (0.5 - float(point[1]) * 1000 / h_mm) * h_px

    return mapping


def rig_of(session) -> MujocoRig:
    """The session's one rig, built on first use from `session.rig` (the config's `rig:` section)."""
    from .settings import RigSettings

    if session is None or getattr(session, "phone", None) is None:
        raise PluginError("the mujoco rig needs the simulated phone: run a simulated task (task.id=...)")
    return session.shared(
        SHARED_KEY,
        lambda: MujocoRig(
            session.phone, RigSettings.from_dict(session.rig), seed=int(getattr(session, "seed", 0) or 0)
        ),
    )
