"""Finding the dot a calibration tap drew: between two rectified views of the calibration screen, the
one new dot, even when it landed against an old one (they blur into one blob through the camera)."""

import cv2
import numpy as np

from periguru.rig.calibration import find_new_dot

BACKGROUND, DOT, RADIUS = 236, 30, 24  # the calibration screen's grey, its dots' and their radius (px)


def screen(dots, blur: float = 2.0, seed: int = 0) -> np.ndarray:
    image = np.full((2340, 1080, 3), BACKGROUND, np.uint8)
    for u, v in dots:
        cv2.circle(image, (u, v), RADIUS, (DOT,) * 3, -1, cv2.LINE_AA)
    image = cv2.GaussianBlur(image, (0, 0), blur)
    noise = np.random.default_rng(seed).normal(0, 2.0, image.shape)
    return np.clip(image + noise, 0, 255).astype(np.uint8)


OLD = [(264, 414), (427, 405), (573, 386), (370, 1711)]


def test_a_new_dot_apart_from_the_old_ones_is_found_where_it_is():
    u, v = find_new_dot(screen(OLD), screen([*OLD, (700, 1700)], seed=1))
    assert abs(u - 700) < 3 and abs(v - 1700) < 3


def test_a_new_dot_against_an_old_one_is_found_where_it_is():
    u, v = find_new_dot(screen(OLD), screen([*OLD, (420, 1720)], seed=1))
    assert abs(u - 420) < 4 and abs(v - 1720) < 4


def test_no_new_dot_and_two_new_dots_are_none():
    assert find_new_dot(screen(OLD), screen(OLD, seed=1)) is None
    assert find_new_dot(screen(OLD), screen([*OLD, (700, 1700), (300, 2000)], seed=1)) is None
