"""Camera `files`: photos of a phone, from a file, a folder or a glob, in order and upright, then
through a rectifier as a camera frame would go."""

import numpy as np
import pytest
from PIL import Image
from rig_vision_frames import BESIDE, frame, screenshot

from periguru.cameras.files import FilesCamera
from periguru.errors import ImageError, PeriguruError, PluginError
from periguru.plugins import get_registry
from periguru.rectifiers.markers import MarkersRectifier
from periguru.rig.rectify_scoring import ssim


def write(path, array):
    Image.fromarray(array).save(path)
    return path


def tiny(value: int) -> np.ndarray:
    return np.full((40, 30, 3), value, np.uint8)


def test_a_folder_gives_its_images_in_name_order_then_says_it_is_done(tmp_path):
    for name, value in (("b.png", 20), ("a.jpg", 10), ("c.PNG", 30)):
        write(tmp_path / name, tiny(value))
    (tmp_path / "notes.txt").write_text("not an image")
    camera = FilesCamera(str(tmp_path))
    seen = [camera.capture() for _ in range(3)]
    assert [f.source.rsplit("/", 1)[-1] for f in seen] == ["a.jpg", "b.png", "c.PNG"]
    assert [int(f.image.mean().round()) for f in seen] == [10, 20, 30]
    with pytest.raises(ImageError, match="all 3 image"):
        camera.capture()


def test_loop_starts_again(tmp_path):
    write(tmp_path / "only.png", tiny(50))
    camera = FilesCamera(str(tmp_path / "only.png"), loop=True)
    assert [camera.capture().image[0, 0, 0] for _ in range(3)] == [50, 50, 50]


def test_a_glob(tmp_path):
    for i in range(3):
        write(tmp_path / f"shot{i}.png", tiny(i * 40))
    write(tmp_path / "other.jpg", tiny(200))
    assert len(FilesCamera(str(tmp_path / "shot*.png")).paths) == 3


def test_exif_orientation_is_applied(tmp_path):
    picture = np.zeros((20, 60, 3), np.uint8)
    picture[:, :10] = 255  # a white band at the left of a wide picture
    image = Image.fromarray(picture)
    exif = image.getexif()
    exif[0x0112] = 6  # "rotate 90° clockwise to view"
    image.save(tmp_path / "phone.jpg", exif=exif, quality=95)
    upright = FilesCamera(str(tmp_path / "phone.jpg")).capture().image
    assert upright.shape[:2] == (60, 20)
    assert upright[:10].mean() > 200 and upright[-10:].mean() < 60  # the band is now at the top


@pytest.mark.parametrize(
    "make",
    [
        lambda p: str(p / "missing"),
        lambda p: str(p),  # an empty folder
        lambda p: str(p / "*.png"),  # a glob that matches nothing
        lambda p: "",
    ],
)
def test_a_path_without_images_is_a_clear_error(tmp_path, make):
    with pytest.raises(PluginError, match="image"):
        FilesCamera(make(tmp_path))


def test_a_broken_image_is_an_image_error(tmp_path):
    (tmp_path / "broken.png").write_bytes(b"\x89PNG not really")
    with pytest.raises(ImageError, match="broken.png"):
        FilesCamera(str(tmp_path)).capture()


@pytest.mark.slow
def test_a_photo_of_the_phone_rectifies_through_the_registry(tmp_path):
    write(tmp_path / "photo.png", frame(BESIDE).image)
    camera = get_registry().create("camera", {"name": "files", "path": str(tmp_path)})
    image = MarkersRectifier().rectify(camera.capture())
    assert ssim(image, screenshot()) >= 0.9
    with pytest.raises(PeriguruError):
        get_registry().create("camera", {"name": "files"})
