"""The paper's augmentations: shape moves every box with the pixels, colour leaves boxes alone and
changes the light, `none` changes nothing."""

import random

import cv2
import numpy as np
import pytest

from periguru.training.yolo.augment import (
    augmented,
    colour_augmented,
    moved_labels,
    parse_augment,
    shape_augmented,
    shape_transform,
)


def _squares():
    image = np.full((704, 320, 3), 255, np.uint8)
    labels = []
    for i, (x, y) in enumerate([(40, 60), (200, 300), (120, 560), (250, 90)]):
        cv2.rectangle(image, (x, y), (x + 40, y + 30), (0, 0, 0), -1)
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
