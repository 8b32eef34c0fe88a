"""uied through a camera: a text field whose fill differs from the page by ~17 grey levels, blurred
as the camera blurs it, is still found (over the wide stencil), and a sharp screen is unchanged."""

import cv2
import numpy as np

from periguru.geometry import Box
from periguru.perception.uied import UiedDetector

PILL = Box(42, 252, 1038, 378)


def _screen(blur: float) -> np.ndarray:
    image = np.full((2340, 1080, 3), (253, 250, 249), np.uint8)
    cv2.rectangle(image, (105, 252), (975, 378), (247, 233, 232), thickness=cv2.FILLED)
    for cx in (105, 975):
        cv2.circle(image, (cx, 315), 63, (247, 233, 232), thickness=cv2.FILLED)
    for k in range(8):  # a hint's glyphs, from the field's left
        x = 150 + k * 36
        cv2.rectangle(image, (x, 290), (x + 24, 340), (90, 90, 90), thickness=cv2.FILLED)
    if blur:
        image = cv2.GaussianBlur(image, (0, 0), blur)
    return image


def _fields(detector: UiedDetector, image: np.ndarray) -> list:
    return [e for e in detector.detect(image) if e.cls == "EditText" and e.box.iou(PILL) >= 0.8]


def test_a_blurred_low_contrast_field_is_found_only_over_the_wide_stencil():
    blurred = _screen(blur=5.0)
    assert not _fields(UiedDetector(soft_reach=0), blurred)
    assert _fields(UiedDetector(soft_reach=6), blurred)


def test_a_sharp_screen_is_detected_the_same_with_and_without_the_wide_stencil():
    sharp = _screen(blur=0)
    with_soft = [(e.cls, e.box.rounded()) for e in UiedDetector(soft_reach=6).detect(sharp)]
    without = [(e.cls, e.box.rounded()) for e in UiedDetector(soft_reach=0).detect(sharp)]
    assert with_soft == without
    assert _fields(UiedDetector(soft_reach=6), sharp)
