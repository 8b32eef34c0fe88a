"""Turn whatever image we were given into RGB uint8, or say clearly why not.

The size is checked before any pixel is converted or decoded (a huge float array or a
decompression bomb is refused, not converted), and every problem is an ImageError.
"""

from __future__ import annotations

import numpy as np

from ..errors import ImageError

MIN_SIDE = 16
MAX_SIDE = 10000
MAX_PIXELS = 40_000_000  # width × height: four 4K frames; a phone screenshot is 2.5 M
_BLOCK_ROWS = 256  # float images are converted this many rows at a time (bounded memory)


def _check_shape(shape: tuple[int, ...]) -> None:
    if len(shape) not in (2, 3) or (len(shape) == 3 and shape[2] not in (1, 3, 4)):
        raise ImageError(f"expected an HxW, HxWx3 or HxWx4 image, got shape {shape}")
    height, width = shape[:2]
    if height * width == 0:
        raise ImageError("the image is empty (0 pixels)")
    check_size(width, height)


def check_size(width: int, height: int) -> None:
    """ImageError unless a width × height picture can be used (MIN_SIDE, MAX_SIDE, MAX_PIXELS)."""
    if min(height, width) < MIN_SIDE:
        raise ImageError(
            f"the image is {width}x{height} px: too small to hold a phone screen (at least {MIN_SIDE} px a side)"
        )
    if max(height, width) > MAX_SIDE or width * height > MAX_PIXELS:
        raise ImageError(
            f"the image is {width}x{height} px: larger than {MAX_SIDE} px a side or "
            f"{MAX_PIXELS // 1_000_000} megapixels; downscale it first"
        )


def _floats_to_uint8(image: np.ndarray) -> np.ndarray:
    """Values in 0..1 (or 0..255) to uint8, block by block; NaN is 0, +inf 255, -inf 0."""

    def clean(block: np.ndarray) -> np.ndarray:
        return np.nan_to_num(block.astype(np.float32), nan=0.0, posinf=255.0, neginf=0.0)

    rows = range(0, image.shape[0], _BLOCK_ROWS)
    peak = max(float(clean(image[r : r + _BLOCK_ROWS]).max()) for r in rows)
    scale = 255.0 if peak <= 1.0 else 1.0
    out = np.empty(image.shape, np.uint8)
    for r in rows:
        out[r : r + _BLOCK_ROWS] = np.clip(clean(image[r : r + _BLOCK_ROWS]) * scale, 0, 255).astype(np.uint8)
    return out


def checked_image(image) -> np.ndarray:
    if image is None:
        raise ImageError("no image: the camera returned nothing")
    try:
        image = np.asarray(image)
    except (ValueError, TypeError, MemoryError) as exc:
        raise ImageError(f"not an image: {exc}") from None
    if image.size == 0:
        raise ImageError("the image is empty (0 pixels)")
    if not (image.dtype == bool or np.issubdtype(image.dtype, np.integer) or np.issubdtype(image.dtype, np.floating)):
        raise ImageError(f"expected an image of numbers, got an array of {image.dtype}")
    _check_shape(image.shape)
    if image.dtype == bool:
        image = image.astype(np.uint8) * 255
    elif image.dtype == np.uint16:
        image = (image >> 8).astype(np.uint8)
    elif np.issubdtype(image.dtype, np.floating):
        image = _floats_to_uint8(image)
    elif image.dtype != np.uint8:
        image = np.clip(image, 0, 255).astype(np.uint8)
    if image.ndim == 2:
        image = np.repeat(image[:, :, None], 3, axis=2)
    if image.shape[2] == 1:
        image = np.repeat(image, 3, axis=2)
    if image.shape[2] == 4:
        image = image[:, :, :3]
    return np.ascontiguousarray(image)


def read_image_file(path) -> np.ndarray:
    """An image file as RGB uint8, or an ImageError that says what is wrong with the file. The size
    in the file's header is checked before a pixel is decoded."""
    import warnings

    from PIL import Image, UnidentifiedImageError

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            with Image.open(path) as picture:
                check_size(*picture.size)
                picture.load()
                return checked_image(np.asarray(picture.convert("RGB")))
    except FileNotFoundError:
        raise ImageError(f"no image file {path}") from None
    except IsADirectoryError:
        raise ImageError(f"{path} is a folder, not an image file") from None
    except UnidentifiedImageError:
        raise ImageError(f"{path} is not an image file PIL can read (PNG, JPEG, ...)") from None
    except Image.DecompressionBombError as exc:
        raise ImageError(f"{path} is too large to decode safely: {exc}") from None
    except (OSError, SyntaxError, ValueError, MemoryError) as exc:
        raise ImageError(f"{path} could not be read, the file may be truncated or corrupt: {exc}") from None
