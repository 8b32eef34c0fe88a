"""Turn whatever image we were given into RGB uint8, or say clearly why not."""
from __future__ import annotations

import numpy as np

from ..errors import ImageError

MIN_SIDE = 16
MAX_SIDE = 10000


def checked_image(image) -> np.ndarray:
    if image is None:
        raise ImageError("no image: the camera returned nothing")
    image = np.asarray(image)
    if image.size == 0:
        raise ImageError("the image is empty (0 pixels)")
    if image.dtype == bool:
        image = image.astype(np.uint8) * 255
    elif image.dtype == np.uint16:
        image = (image >> 8).astype(np.uint8)
    elif image.dtype != np.uint8:
        if not (np.issubdtype(image.dtype, np.integer) or np.issubdtype(image.dtype, np.floating)):
            raise ImageError(f"expected an image of numbers, got an array of {image.dtype}")
        if np.issubdtype(image.dtype, np.floating):
            image = np.nan_to_num(image.astype(np.float64), nan=0.0, posinf=255.0, neginf=0.0)
            if image.max() <= 1.0:
                image = image * 255.0
        image = np.clip(image, 0, 255).astype(np.uint8)
    if image.ndim == 2:
        image = np.repeat(image[:, :, None], 3, axis=2)
    if image.ndim != 3 or image.shape[2] not in (1, 3, 4):
        raise ImageError(f"expected an HxW, HxWx3 or HxWx4 image, got shape {image.shape}")
    if image.shape[2] == 1:
        image = np.repeat(image, 3, axis=2)
    if image.shape[2] == 4:
        image = image[:, :, :3]
    height, width = image.shape[:2]
    if min(height, width) < MIN_SIDE:
        raise ImageError(f"the image is {width}x{height} px: too small to hold a phone screen "
                         f"(at least {MIN_SIDE} px a side)")
    if max(height, width) > MAX_SIDE:
        raise ImageError(f"the image is {width}x{height} px: larger than {MAX_SIDE} px a side; "
                         f"downscale it first")
    return np.ascontiguousarray(image)


def read_image_file(path) -> np.ndarray:
    """An image file as RGB uint8, or an ImageError that says what is wrong with the file."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as picture:
            picture.load()
            return checked_image(np.asarray(picture.convert("RGB")))
    except FileNotFoundError:
        raise ImageError(f"no image file {path}") from None
    except UnidentifiedImageError:
        raise ImageError(f"{path} is not an image file PIL can read (PNG, JPEG, ...)") from None
    except (OSError, SyntaxError) as exc:
        raise ImageError(f"{path} could not be read, the file may be truncated or corrupt: {exc}") from None
