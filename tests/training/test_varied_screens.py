"""Varied training screens (launchers, iOS chrome, ads, pictures, many fonts and scripts): every recipe
draws, its ground truth stays inside the screen in known classes, and the labels sit on drawn ink."""

import random

import numpy as np
import pytest

from periguru.perception.yolo.classes import CLASSES
from periguru.sim.layout.varied.screen import RECIPES, SIZES, varied_screen
from periguru.sim.render import font_catalog
from periguru.training.yolo.data import samples


@pytest.mark.parametrize("recipe", RECIPES)
def test_each_recipe_labels_only_known_classes_inside_the_screen(recipe):
    for seed in range(3):
        pixels, labels = varied_screen(random.Random(seed), (1080, 2340), recipe=recipe)
        assert pixels.shape == (2340, 1080, 3) and pixels.dtype == np.uint8
        assert len(labels) >= 3, recipe
        for cls, box in labels:
            assert cls in CLASSES
            assert 0 <= box.x0 < box.x1 <= 1080 and 0 <= box.y0 < box.y1 <= 2340


def test_a_launcher_home_screen_has_a_grid_of_app_icons_with_names():
    pixels, labels = varied_screen(random.Random(4), (1080, 2340), recipe="home")
    icons = [b for c, b in labels if c == "Icon" and b.width > 80]
    assert len(icons) >= 8
    rows = {round(b.y0 / 20) for b in icons}
    assert len(rows) >= 2  # a grid (or a grid and a dock), not one row


def test_labelled_boxes_hold_ink_that_differs_from_their_surroundings():
    """A labelled Text or Icon is drawn: its box is not one flat colour."""
    for seed in range(6):
        pixels, labels = varied_screen(random.Random(seed), (720, 1280))
        for cls, box in labels:
            if cls in ("Text", "Icon", "Image"):
                crop = pixels[int(box.y0) : int(box.y1), int(box.x0) : int(box.x1)]
                assert crop.reshape(-1, 3).std(0).max() > 3, (seed, cls, box)


def test_the_same_seed_draws_the_same_screen_and_sizes_vary():
    a = varied_screen(random.Random(9))
    b = varied_screen(random.Random(9))
    assert np.array_equal(a[0], b[0]) and a[1] == b[1]
    shapes = {varied_screen(random.Random(s))[0].shape[:2] for s in range(12)}
    assert len(shapes) >= 3 and all((w, h) in SIZES for h, w in shapes)


def test_many_font_families_and_another_script_when_installed():
    latin = font_catalog.families("latin")
    assert latin, "Roboto or DejaVu at least"
    if len(font_catalog.installed()) < 10:
        pytest.skip("install fonts-noto-core fonts-noto-cjk fonts-liberation2 fonts-lato for more families")
    assert len(latin) >= 8 and "cjk" in font_catalog.scripts()


def test_training_samples_mix_varied_screens_in_letterboxed_pixels():
    made = list(samples(6, seed=2, input_size=(160, 352), varied=1.0))
    assert {s.name.split("/")[0] for s in made} == {"varied"}
    for s in made:
        assert s.image.shape == (352, 160, 3)
        assert len(s.labels) and (s.labels[:, [1, 3]] <= 160.5).all() and (s.labels[:, [2, 4]] <= 352.5).all()
        assert (s.labels[:, 3] > s.labels[:, 1]).all()
