"""Every app loads, and its start screen renders in every theme, deterministically."""

from __future__ import annotations

import numpy as np
import pytest

from periguru.sim.render.themes import theme_names
from periguru.sim.runtime.phone import Phone
from periguru.sim.spec.apps import app_ids, get_app

APPS = app_ids()
DOMAINS = ("news", "social", "shopping", "learning")


def test_ten_apps_over_the_four_domains():
    domains = {}
    for app in APPS:
        domains.setdefault(get_app(app).domain, []).append(app)
    assert len(APPS) == 10, APPS
    assert sorted(domains) == sorted(DOMAINS), domains
    assert all(len(apps) >= 2 for apps in domains.values()), domains


@pytest.mark.slow
@pytest.mark.parametrize("app", APPS)
def test_start_screen_renders_in_every_theme(app):
    shots = {}
    for theme in theme_names():
        image = Phone(app, theme=theme).screenshot()
        assert image.shape == (2340, 1080, 3) and image.dtype == np.uint8
        assert image.std() > 20, f"{app} in {theme} is almost blank"
        shots[theme] = image
    assert not np.array_equal(shots["light"], shots["dark"])
    assert not np.array_equal(shots["light"], shots["ocean"])


@pytest.mark.parametrize("app", APPS)
def test_rendering_is_deterministic(app):
    first = Phone(app, theme="sunset-dark-large", seed=7).screenshot()
    again = Phone(app, theme="sunset-dark-large", seed=7).screenshot()
    assert np.array_equal(first, again)


@pytest.mark.parametrize("app", APPS)
def test_start_screen_has_text_and_something_to_touch(app):
    nodes = Phone(app).nodes()
    assert sum(1 for n in nodes if n.text.strip()) >= 5
    assert sum(1 for n in nodes if n.clickable and n.vins) >= 3
