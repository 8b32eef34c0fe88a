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
    elif image.dtype != np.uint8:
        if np.issubdtype(image.dtype, np.floating):
            scale = 255.0 if float(np.nanmax(image)) <= 1.0 else 1.0
            image = np.clip(np.nan_to_num(image) * scale, 0, 255).astype(np.uint8)
        else:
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
