"""Images that are huge, odd or broken: the size is checked before any conversion, and every
problem is an ImageError (never a DecompressionBombError, MemoryError or ValueError)."""

from __future__ import annotations

import struct
import zlib

import numpy as np
import pytest
from hardening_helpers import time_limit
from PIL import Image

from periguru.errors import ImageError
from periguru.perception.image_checks import MAX_PIXELS, MAX_SIDE, checked_image, read_image_file

ARRAYS = {
    "huge float image": lambda: np.zeros((20_000, 20_000, 3), np.float64),  # calloc'd: cheap until touched
    "wide float image": lambda: np.zeros((100, 60_000), np.float32),
    "too many pixels": lambda: np.zeros((9_000, 9_000, 3), np.uint8),
    "tiny": lambda: np.zeros((4, 4, 3), np.uint8),
    "empty": lambda: np.zeros((0, 100, 3), np.uint8),
    "two channels": lambda: np.zeros((100, 100, 2), np.uint8),
    "five dimensions": lambda: np.zeros((2, 2, 20, 20, 3), np.uint8),
    "strings": lambda: np.array([["a"] * 20] * 20),
    "objects": lambda: np.array([[object()] * 20] * 20, dtype=object),
    "complex": lambda: np.zeros((20, 20, 3), np.complex64),
    "ragged": lambda: [[1, 2, 3], [1]],
    "none": lambda: None,
    "a string": lambda: "image.png",
}


@pytest.mark.parametrize("name", ARRAYS)
def test_an_unusable_array_is_an_image_error_in_time(name):
    with time_limit(), pytest.raises(ImageError):
        checked_image(ARRAYS[name]())


def test_odd_values_still_convert():
    floats = np.full((32, 32, 3), np.nan, np.float32)
    floats[0, 0] = np.inf
    assert checked_image(floats).dtype == np.uint8
    assert checked_image(np.full((32, 32), 70_000, np.int64)).max() == 255
    assert checked_image(np.ones((32, 32), bool)).max() == 255


def png_claiming(width: int, height: int) -> bytes:
    """A small PNG whose header claims width × height (its pixel data is a few bytes)."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b"")
    )


FILES = {
    "15000 x 15000 png (a decompression bomb)": lambda p: p.write_bytes(png_claiming(15_000, 15_000)),
    "11000 x 100 png": lambda p: p.write_bytes(png_claiming(11_000, 100)),
    "9000 x 9000 png": lambda p: p.write_bytes(png_claiming(9_000, 9_000)),
    "truncated png": lambda p: p.write_bytes(png_claiming(400, 400)),
    "not an image": lambda p: p.write_text("hello"),
    "empty file": lambda p: p.write_bytes(b""),
    "a folder": lambda p: p.mkdir(),
    "missing": lambda p: None,
}


@pytest.mark.parametrize("name", FILES)
def test_an_unusable_file_is_an_image_error_in_time(tmp_path, name):
    path = tmp_path / "picture.png"
    FILES[name](path)
    with time_limit(), pytest.raises(ImageError):
        read_image_file(path)


def test_a_good_file_still_reads(tmp_path):
    Image.new("RGB", (64, 48), (10, 20, 30)).save(tmp_path / "ok.png")
    assert read_image_file(tmp_path / "ok.png").shape == (48, 64, 3)
    assert MAX_SIDE == 10_000 and MAX_PIXELS == 40_000_000
