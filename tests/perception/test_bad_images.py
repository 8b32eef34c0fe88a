"""Bad pictures give a clear ImageError or an empty screen, never a crash."""

import io

import numpy as np
import pytest
from PIL import Image

from periguru.errors import ImageError
from periguru.perception.image_checks import checked_image, read_image_file


@pytest.mark.slow
@pytest.mark.parametrize("value", [0, 255, 128])
def test_a_uniform_screen_is_an_empty_screen(perception, value):
    screen = perception.perceive(np.full((2340, 1080, 3), value, np.uint8))
    assert screen.elements == [] and screen.order == []
    assert (screen.width, screen.height) == (1080, 2340)
    assert set(screen.timings) >= {"detector", "ocr", "merge", "clusterer", "sorter"}


def test_noise_finishes(perception):
    rng = np.random.default_rng(0)
    screen = perception.perceive(rng.integers(0, 256, (1170, 540, 3), dtype=np.uint8))
    assert screen.width == 540  # whatever it finds, it finishes and numbers it
    assert screen.order == list(range(1, len(screen.order) + 1))


@pytest.mark.parametrize("shape", [(10, 10, 3), (2340, 8, 3), (0, 0, 3)])
def test_a_tiny_image_is_refused(perception, shape):
    with pytest.raises(ImageError, match="too small|empty"):
        perception.perceive(np.zeros(shape, np.uint8))


def test_a_huge_image_is_refused_with_advice(perception):
    with pytest.raises(ImageError, match="downscale"):
        perception.perceive(np.zeros((12000, 100, 3), np.uint8))


@pytest.mark.slow
def test_a_large_image_still_works(perception, painted):
    big = np.asarray(Image.fromarray(painted.image).resize((2160, 4680)))
    screen = perception.perceive(big)
    texts = [e.text for e in screen.walk() if e.text]
    assert "Alice Johnson" in texts and "SEND" in texts


@pytest.mark.slow
def test_non_rgb_images_are_converted(perception, painted):
    grey = np.asarray(Image.fromarray(painted.image).convert("L"))
    rgba = np.dstack([painted.image, np.full(painted.image.shape[:2], 255, np.uint8)])
    floats = painted.image.astype(np.float32) / 255
    for image in (grey, rgba, floats):
        texts = {e.text for e in perception.perceive(image).walk()}
        assert "Alice Johnson" in texts


@pytest.mark.parametrize(
    "bad", [np.zeros((20, 20, 2), np.uint8), np.zeros((4, 20, 20, 3), np.uint8), np.array([["a"] * 20] * 20), None]
)
def test_unusable_arrays_are_refused(bad):
    with pytest.raises(ImageError):
        checked_image(bad)


def test_a_truncated_file_is_refused(tmp_path, painted):
    buffer = io.BytesIO()
    Image.fromarray(painted.image).save(buffer, "PNG")
    path = tmp_path / "cut.png"
    path.write_bytes(buffer.getvalue()[: len(buffer.getvalue()) // 2])
    with pytest.raises(ImageError, match="truncated"):
        read_image_file(path)
    (tmp_path / "not.png").write_text("hello")
    with pytest.raises(ImageError, match="not an image"):
        read_image_file(tmp_path / "not.png")
    with pytest.raises(ImageError, match="no image file"):
        read_image_file(tmp_path / "missing.png")
