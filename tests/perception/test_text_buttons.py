"""Text or TextButton on real phone screens: tabs at every display size, flat buttons by their
accent colour, section overlines that share that colour but are no buttons. Tuning themes only."""

import pytest

from periguru.evaluation.scoring import match

phone_module = pytest.importorskip("periguru.sim.runtime.phone")
SIZE = (1080, 2340)


def perceived(perception, app, screen, theme):
    phone = phone_module.Phone(app, theme=theme, size=SIZE, seed=0, start=screen)
    return phone, perception.perceive(phone.screenshot())


def classes_on(screen, box):
    return [e.cls for e in screen.walk() if e.box.iou(box) >= 0.5]


@pytest.mark.slow
@pytest.mark.parametrize("theme", ["slate-dark-compact", "sunset-dark-large", "light"])
def test_tabs_are_buttons_filling_their_cells_at_any_display_size(perception, theme):
    phone, screen = perceived(perception, "campus", "home", theme)
    tabs = [n for n in phone.nodes() if n.vins == "TextButton" and n.text in ("In progress", "Saved", "Completed")]
    assert len(tabs) == 3
    buttons = [e.box for e in screen.walk() if e.cls == "TextButton"]
    assert len(match([t.bounds for t in tabs], buttons, 0.7)) == 3


@pytest.mark.parametrize(
    "app,screen,theme",
    [
        ("messages", "settings", "sand"),
        ("headlines", "settings", "grape"),
    ],
)
@pytest.mark.slow
def test_a_section_overline_in_the_accent_colour_stays_text(perception, app, screen, theme):
    phone, perceived_screen = perceived(perception, app, screen, theme)
    overlines = [n for n in phone.nodes() if n.vins == "Text" and n.text == "Notifications"]
    assert overlines
    for node in overlines:
        assert classes_on(perceived_screen, node.bounds) == ["Text"], node.bounds


@pytest.mark.slow
def test_a_flat_button_in_the_accent_colour_is_a_button(perception):
    phone, screen = perceived(perception, "headlines", "article", "ocean")
    button = next(n for n in phone.nodes() if n.vins == "TextButton" and n.text == "Read comments")
    assert "TextButton" in classes_on(screen, button.bounds)
