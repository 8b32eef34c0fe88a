"""The printed holder plate: every marker where PhoneCase says, readable by OpenCV's detector."""

import cv2
import numpy as np

from periguru.rig.phone_case import PhoneCase


def test_marker_sheet_shows_each_marker_at_its_place():
    case = PhoneCase()
    px_per_mm = 10.0
    sheet = case.marker_sheet(px_per_mm)
    left, top, right, bottom = case.sheet_extent_mm()
    assert sheet.shape == (round((bottom - top) * px_per_mm), round((right - left) * px_per_mm))
    detector = cv2.aruco.ArucoDetector(case.aruco_dictionary(), cv2.aruco.DetectorParameters())
    corners, ids, _ = detector.detectMarkers(sheet)
    assert sorted(ids.ravel().tolist()) == list(case.marker_ids)
    for marker_corners, marker_id in zip(corners, ids.ravel()):
        marker = next(m for m in case.markers if m.id == marker_id)
        expected = (np.array(case.marker_corners_mm(marker)) - (left, top)) * px_per_mm
        # the detector reports pixel-centre coordinates of the marker's outer corners
        assert np.abs(marker_corners.reshape(4, 2) - expected).max() < 1.5


def test_marker_ids_run_clockwise_from_the_top_left():
    case = PhoneCase()
    centres = {m.id: (m.x_mm, m.y_mm) for m in case.markers}
    assert centres[0][0] < 0 and centres[0][1] < 0
    assert centres[1][0] > case.screen_width_mm and centres[1][1] < 0
    assert centres[2][0] > case.screen_width_mm and centres[2][1] > case.screen_height_mm
    assert centres[3][0] < 0 and centres[3][1] > case.screen_height_mm
