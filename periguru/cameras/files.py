"""Camera `files`: frames from image files, so that perception and the rectifiers run on photos of
your own phone. `path` is one image, a folder (its images in name order) or a glob pattern
(`photos/*.jpg`); each capture() gives the next image, upright as its EXIF orientation says; after
the last, `loop` starts again, else the episode ends with a clear error.

    periguru camera=files camera.path=photos/ rectifier=contour rectifier.top=image_top ...
"""

from __future__ import annotations

import glob
import os
from pathlib import Path

import numpy as np

from .. import hookimpl
from ..errors import ImageError, PluginError
from ..perception.image_checks import checked_image
from ..screen import Frame

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".webp", ".tif", ".tiff")


def image_paths(path: str) -> list[Path]:
    """The images `path` names, in order: the file itself, a folder's images by name, or a glob's."""
    expanded = os.path.expanduser(str(path))
    target = Path(expanded)
    if target.is_dir():
        found = sorted(p for p in target.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file())
        if not found:
            raise PluginError(f"the folder {target} holds no images ({', '.join(IMAGE_SUFFIXES)})")
        return found
    if target.is_file():
        return [target]
    if any(c in expanded for c in "*?["):
        found = sorted(Path(p) for p in glob.glob(expanded) if Path(p).suffix.lower() in IMAGE_SUFFIXES)
        if not found:
            raise PluginError(f"no image matches {expanded!r}")
        return found
    raise PluginError(
        f"no image file or folder {target}: give camera.path as a file, a folder or a glob such as 'photos/*.jpg'"
    )


def read_upright(path: Path) -> np.ndarray:
    """An image file as RGB uint8, turned as its EXIF orientation says (phone photos carry one)."""
    from PIL import Image, ImageOps, UnidentifiedImageError

    try:
        with Image.open(path) as picture:
            return checked_image(np.asarray(ImageOps.exif_transpose(picture).convert("RGB")))
    except FileNotFoundError:
        raise ImageError(f"the image {path} is gone (it was there when the camera started)") from None
    except UnidentifiedImageError:
        raise ImageError(f"{path} is not an image file PIL can read (PNG, JPEG, ...)") from None
    except (OSError, SyntaxError) as exc:
        raise ImageError(f"{path} could not be read, the file may be truncated or corrupt: {exc}") from None


class FilesCamera:
    """`path`: an image, a folder of images or a glob; `loop`: after the last image, start again."""

    def __init__(self, path: str = "", loop: bool = False):
        if not path:
            raise PluginError("the files camera needs camera.path: an image, a folder of images, or a glob")
        self.paths, self.loop, self.next = image_paths(path), loop, 0

    def capture(self) -> Frame:
        if self.next >= len(self.paths):
            if not self.loop:
                raise ImageError(
                    f"the files camera has shown all {len(self.paths)} image(s) from "
                    f"{self.paths[0].parent}; add images, or set camera.loop=true"
                )
            self.next = 0
        path = self.paths[self.next]
        self.next += 1
        return Frame(read_upright(path), source=str(path), timestamp=path.stat().st_mtime)


@hookimpl
def register_cameras(register):
    register("files", FilesCamera)
