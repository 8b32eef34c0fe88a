"""The MuJoCo scene seen through the rig's camera: markers where PhoneCase says, the phone's screen
re-uploaded when it redraws, the arm parked out of the view."""

import cv2
import numpy as np
from conftest import small_settings

from periguru.rig.phone_case import PhoneCase
from periguru.screen import Frame
from periguru.sim.runtime.phone import Phone
from periguru_mujoco.rig import MujocoRig
from periguru_mujoco.scene import SCREEN_FACE
from periguru_mujoco.textures import PLATE_MARGIN_MM, PLATE_PX_PER_MM, plate_image


def detect_markers(image):
    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
    corners, ids, _ = cv2.aruco.ArucoDetector(dictionary).detectMarkers(cv2.cvtColor(image, cv2.COLOR_RGB2GRAY))
    return {int(i): c.reshape(4, 2) for c, i in zip(corners, [] if ids is None else ids.ravel())}


def test_the_plate_print_has_each_marker_at_its_phone_case_place():
    case = PhoneCase()
    found = detect_markers(plate_image(case))
    assert sorted(found) == [0, 1, 2, 3]
    for marker in case.markers:
        centre = found[marker.id].mean(axis=0) / PLATE_PX_PER_MM - PLATE_MARGIN_MM
        assert np.allclose(centre, (marker.x_mm, marker.y_mm), atol=0.2)


def test_the_camera_frame_shows_the_four_markers_around_the_screen(news_rig):
    frame = news_rig.capture()
    assert isinstance(frame, Frame) and frame.source == "mujoco"
    assert frame.image.shape == (360, 640, 3) and frame.image.dtype == np.uint8
    found = detect_markers(frame.image)
    assert sorted(found) == [0, 1, 2, 3]
    # clockwise from the screen's top-left: the quad they span is convex and holds the screen's centre
    centres = np.array([found[i].mean(axis=0) for i in range(4)], np.float32)
    assert cv2.pointPolygonTest(centres.reshape(-1, 1, 2), (320.0, 180.0), False) > 0


def test_the_screen_texture_follows_the_phone(news_rig):
    before = news_rig.render().astype(int)
    news_rig.phone.tap(540, 1500)  # open an article through the phone itself: the texture must follow
    after = news_rig.render().astype(int)
    assert np.abs(after - before).mean() > 3
    assert news_rig.shown_version == news_rig.phone.version


def test_the_parked_arm_covers_no_screen_pixel(news_rig):
    screen_face = news_rig._geom(SCREEN_FACE)
    seen = news_rig.render(segmentation=True)[:, :, 0]
    unhidden = news_rig.render(segmentation=True, hide_arm=True)[:, :, 0]
    assert (unhidden == screen_face).sum() > 1000
    assert ((seen == screen_face) == (unhidden == screen_face)).all()


def test_camera_settings_change_the_frame():
    phone = Phone("news")
    bright = small_settings(320, 180)
    bright.camera.exposure_ev = 1.0
    dark = small_settings(320, 180)
    dark.camera.exposure_ev = -1.0
    images = []
    for settings in (bright, dark):
        rig = MujocoRig(phone, settings)
        images.append(rig.capture().image.astype(float).mean())
        rig.close()
    assert images[0] > images[1] * 1.5


def test_after_a_tap_the_arm_parks_out_of_the_view_before_the_frame(news_rig):
    news_rig.tap(*news_rig.true_screen_to_arm(540, 1170))
    assert not news_rig.parked
    screen_face = news_rig._geom(SCREEN_FACE)
    hovering = news_rig.render(segmentation=True)[:, :, 0]
    clear = news_rig.render(segmentation=True, hide_arm=True)[:, :, 0]
    assert ((clear == screen_face) & (hovering != screen_face)).sum() > 500  # the hovering arm hides the screen
    news_rig.capture()
    assert news_rig.parked
    seen = news_rig.render(segmentation=True)[:, :, 0]
    unhidden = news_rig.render(segmentation=True, hide_arm=True)[:, :, 0]
    assert ((seen == screen_face) == (unhidden == screen_face)).all()
