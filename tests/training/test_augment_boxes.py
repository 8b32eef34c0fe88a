"""The paper's augmentations: shape moves every box with the pixels (as the element's upright box,
as tight as the content), colour leaves boxes alone and changes the light, `none` changes nothing;
the jitter shifts and scales the content and its boxes exactly."""

import random

import cv2
import numpy as np
import pytest

from periguru.training.yolo.augment import (
    MAX_SHIFT,
    augmented,
    colour_augmented,
    jitter_transform,
    moved_labels,
    parse_augment,
    shape_augmented,
    shape_transform,
)


def _squares():
    image = np.full((704, 320, 3), 255, np.uint8)
    labels = []
    for i, (x, y) in enumerate([(40, 60), (200, 300), (120, 560), (250, 90)]):
        image[y : y + 30, x : x + 40] = 0
        labels.append((i % 3, x, y, x + 40, y + 30))
    return image, np.asarray(labels, np.float32)


def test_a_shape_change_moves_each_box_onto_its_moved_square():
    image, labels = _squares()
    for seed in range(8):
        warped, moved = shape_augmented(image, labels, random.Random(seed))
        assert len(moved) == len(labels) and (moved[:, 0] == labels[:, 0]).all()
        dark = warped.max(2) < 100
        for row in moved:
            x0, y0, x1, y1 = (int(round(v)) for v in row[1:])
            inside = dark[y0:y1, x0:x1].sum()
            assert inside >= 0.9 * 40 * 30 * 0.8  # the square's ink lies in its new box
            grown = dark[max(0, y0 - 4) : y1 + 4, max(0, x0 - 4) : x1 + 4].sum()
            assert grown - inside < 0.1 * inside  # and hardly any of it outside


def _turn(degrees: float, centre: tuple[float, float]) -> np.ndarray:
    return np.vstack([cv2.getRotationMatrix2D(centre, degrees, 1.0), [0, 0, 1]])


def test_a_turned_text_line_keeps_its_upright_size_not_its_turned_corners_box():
    line = np.asarray([[0, 60, 300, 236, 353]], np.float32)  # 176 x 53, as a 1080-wide screen's text line
    moved = moved_labels(line, _turn(3.0, (148.0, 326.5)), 320, 704)[0]
    assert moved[3] - moved[1] == pytest.approx(176, abs=0.5)
    assert moved[4] - moved[2] == pytest.approx(53, abs=0.5)  # the corners' box would be 62 tall
    assert (moved[1:3] + moved[3:5]) / 2 == pytest.approx([148.0, 326.5], abs=0.01)


def test_warped_boxes_are_as_tight_as_the_warped_ink():
    image, labels = _squares()
    share = []
    for seed in range(12):
        warped, moved = shape_augmented(image, labels, random.Random(seed))
        ink = (255 - warped.max(2).astype(np.float64)) / 255
        for row in moved:
            x0, y0, x1, y1 = row[1:]
            top, left = max(0, int(y0) - 8), max(0, int(x0) - 8)
            around = ink[top : int(y1) + 8, left : int(x1) + 8]
            ys, xs = np.indices(around.shape) + np.reshape([top, left], (2, 1, 1))
            centre = ((xs * around).sum() / around.sum(), (ys * around).sum() / around.sum())
            assert centre == pytest.approx(((x0 + x1) / 2, (y0 + y1) / 2), abs=0.75)  # the box sits on the ink
            share.append(around.sum() / ((x1 - x0) * (y1 - y0)))
    assert min(share) > 0.97 and max(share) < 1.03  # as much as the ink covers, no more


def test_the_jitter_moves_the_content_and_its_boxes_together():
    image, labels = _squares()
    for seed in range(6):
        m = jitter_transform(random.Random(seed))
        assert abs(m[0, 2]) <= MAX_SHIFT and abs(m[1, 2]) <= MAX_SHIFT and m[0, 1] == m[1, 0] == 0
        out, moved = augmented(image, labels, parse_augment("none"), random.Random(seed), jitter=1.0)
        assert len(moved) == len(labels)
        dark = out.max(2) < 128
        for row in moved:
            x0, y0, x1, y1 = row[1:]
            ys, xs = np.nonzero(dark[int(y0) - 6 : int(y1) + 6, int(x0) - 6 : int(x1) + 6])
            ink = (xs.min() + int(x0) - 6, ys.min() + int(y0) - 6, xs.max() + int(x0) - 5, ys.max() + int(y0) - 5)
            assert np.allclose(ink, (x0, y0, x1, y1), atol=1.0)
    out, moved = augmented(image, labels, parse_augment("none"), random.Random(0), jitter=0.0)
    assert out is image and moved is labels


def test_boxes_pushed_out_of_the_picture_are_dropped():
    labels = np.asarray([[0, 0, 0, 10, 10], [1, 100, 100, 140, 130]], np.float32)
    shift = np.float32([[1, 0, -300], [0, 1, 0], [0, 0, 1]])
    assert len(moved_labels(labels, shift, 320, 704)) == 0
    identity = np.eye(3, dtype=np.float64)
    assert np.allclose(moved_labels(labels, identity, 320, 704), labels)


def test_the_transform_is_small():
    m = shape_transform(320, 704, random.Random(3))
    corners = cv2.perspectiveTransform(np.float32([[[0, 0], [320, 0], [320, 704], [0, 704]]]), m)[0]
    assert np.abs(corners - [[0, 0], [320, 0], [320, 704], [0, 704]]).max() < 0.12 * 704


def test_colour_changes_the_pixels_but_not_the_boxes():
    image, labels = _squares()
    out, same = augmented(image, labels, parse_augment("colour"), random.Random(1), chance=1.0)
    assert same is labels and out.shape == image.shape and not np.array_equal(out, image)
    lit = colour_augmented(np.full((704, 320, 3), 128, np.uint8), random.Random(5)).astype(float)
    assert lit[:100].mean() != pytest.approx(lit[-100:].mean(), abs=0.5)  # the light is uneven


def test_none_is_the_identity_and_bad_choices_are_refused():
    image, labels = _squares()
    out, same = augmented(image, labels, parse_augment("none"), random.Random(0), chance=1.0)
    assert out is image and same is labels
    assert parse_augment("shape+colour") == {"shape", "colour"}
    with pytest.raises(ValueError, match="none, shape, colour, shape\\+colour"):
        parse_augment("rotate")
