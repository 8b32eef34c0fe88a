"""A `Prompt` as OpenAI-style chat messages, with the screenshot as a PNG data URL."""

from __future__ import annotations

import base64
import io

import numpy as np
from PIL import Image

from ..errors import ImageError
from ..stages import Prompt


def png_data_url(image: np.ndarray, max_side: int = 0) -> str:
    """Encode an RGB (or grey) uint8 image as `data:image/png;base64,...`, shrunk so that its
    longer side is at most `max_side` pixels (0 keeps the size)."""
    if not isinstance(image, np.ndarray) or image.ndim not in (2, 3) or image.size == 0:
        raise ImageError(
            f"the screenshot to send must be an HxW or HxWx3 array, got {type(image).__name__}"
            f"{getattr(image, 'shape', '')}"
        )
    picture = Image.fromarray(np.ascontiguousarray(image.astype(np.uint8)))
    if max_side and max(picture.size) > max_side:
        scale = max_side / max(picture.size)
        picture = picture.resize(
            (max(1, round(picture.width * scale)), max(1, round(picture.height * scale))), Image.LANCZOS
        )
    buffer = io.BytesIO()
    picture.save(buffer, format="PNG", optimize=False)
    return "data:image/png;base64," + base64.b64encode(buffer.getvalue()).decode("ascii")


def chat_messages(
    prompt: Prompt, use_image: bool = False, image_max_side: int = 0, image_detail: str = "auto"
) -> list[dict]:
    """System + user messages; the user message carries the picture when `use_image` is on and
    the prompt has one."""
    messages = []
    if prompt.system:
        messages.append({"role": "system", "content": prompt.system})
    if use_image and prompt.image is not None:
        content = [
            {"type": "text", "text": prompt.text},
            {
                "type": "image_url",
                "image_url": {"url": png_data_url(prompt.image, image_max_side), "detail": image_detail},
            },
        ]
        messages.append({"role": "user", "content": content})
    else:
        messages.append({"role": "user", "content": prompt.text})
    return messages
