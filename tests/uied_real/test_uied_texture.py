"""uied on screens with real photographs in them: a photo is one Image or nothing, never hundreds of
specks; app icons over a photo wallpaper are still found; a camera's grain is not taken for a
picture (the detector behaves there as it did before texture was looked for)."""

import numpy as np
import pytest
from photo_screens import HEIGHT, WIDTH, home_screen, page_with_noise, page_with_photo, wallpaper

from periguru.perception.uied import UiedDetector


@pytest.fixture(scope="module")
def detector() -> UiedDetector:
    return UiedDetector()


def _found(elements, box, iou=0.5) -> bool:
    return any(e.box.iou(box) >= iou for e in elements)


@pytest.mark.parametrize("name, night", [("china.jpg", False), ("china.jpg", True), ("flower.jpg", False)])
def test_a_photo_wallpaper_alone_is_not_boxed_as_specks(detector, name, night):
    elements = detector.detect(wallpaper(name, night))
    assert len(elements) <= 3, [(e.cls, e.box.rounded()) for e in elements]
    assert not [e for e in elements if e.cls in ("Icon", "Text")]


@pytest.mark.parametrize("name", ["china.jpg", "flower.jpg"])
def test_app_icons_over_a_photo_wallpaper_are_found(detector, name):
    screen = home_screen(name)
    elements = detector.detect(screen.image)
    found = [box for box in screen.icons if _found(elements, box)]
    assert len(found) >= 10, f"{len(found)} of {len(screen.icons)} app icons"
    assert len(elements) <= 2 * screen.labelled


@pytest.mark.parametrize("name", ["china.jpg", "flower.jpg"])
def test_a_home_screen_at_night_has_at_most_twice_its_labelled_elements(detector, name):
    screen = home_screen(name, night=True)
    elements = detector.detect(screen.image)
    assert len(elements) <= 2 * screen.labelled
    assert [box for box in screen.icons if _found(elements, box)]


@pytest.mark.parametrize("dark", [False, True])
def test_a_photo_in_a_card_is_one_image_with_nothing_boxed_inside_it(detector, dark):
    screen = page_with_photo(dark=dark)
    elements = detector.detect(screen.image)
    picture = screen.pictures[0]
    assert [e for e in elements if e.cls == "Image" and e.box.iou(picture) >= 0.8]
    inside = [e for e in elements if e.box.iou(picture) < 0.8 and picture.ioa(e.box) > 0.5]
    assert not inside, [(e.cls, e.box.rounded()) for e in inside]
    assert _found(elements, screen.icons[0])  # the button under it


def test_a_patch_of_sensor_noise_holds_no_element(detector):
    screen = page_with_noise()
    elements = detector.detect(screen.image)
    patch_elements = [e for e in elements if e.box.center.y > 500 and e.box.center.y < 1700]
    assert len(patch_elements) <= 1, [(e.cls, e.box.rounded()) for e in patch_elements]
    assert _found(elements, screen.labels[0])


def test_a_camera_grain_over_the_whole_screen_is_no_texture():
    screen = page_with_photo()
    grain = np.random.default_rng(1).normal(0.0, 2.0, (HEIGHT, WIDTH, 1))
    frame = (screen.image.astype(np.float32) + grain).clip(0, 255).round().astype(np.uint8)
    with_texture = [(e.cls, e.box.rounded()) for e in UiedDetector().detect(frame)]
    without = [(e.cls, e.box.rounded()) for e in UiedDetector(texture_density=0).detect(frame)]
    assert with_texture == without


@pytest.mark.parametrize("app, screen, theme", [("bazaar", "home", "forest-dark"), ("messages", "home", "light")])
def test_a_simulated_phone_screen_is_detected_as_without_texture(app, screen, theme):
    from periguru.sim.runtime.phone import Phone

    image = Phone(app, theme=theme, size=(1080, 2340), seed=0, start=screen).screenshot()
    with_texture = [(e.cls, e.box.rounded()) for e in UiedDetector().detect(image)]
    without = [(e.cls, e.box.rounded()) for e in UiedDetector(texture_density=0).detect(image)]
    assert with_texture == without
