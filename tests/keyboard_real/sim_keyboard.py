"""The simulated phone's compose screen with its keyboard open, and the uied detector's widgets on it
(plain cached functions: a conftest.py here would shadow other folders' `from conftest import`)."""

from functools import cache


@cache
def sim_keyboard_phone():
    """The chirp compose screen in the rose theme, its text field tapped."""
    from periguru.sim.runtime.phone import Phone

    phone = Phone("chirp", theme="rose", size=(1080, 2340), seed=0, start="compose")
    field = next(n for n in phone.nodes() if n.vins == "EditText" and n.on_tap)
    phone.tap(field.bounds.center.x, field.bounds.center.y)
    assert phone.keyboard_visible
    return phone


@cache
def sim_keyboard_widgets():
    """The picture, the uied detector's widgets inside the system bars, and the picture's size."""
    from periguru.perception.chrome import nav_bar_top, status_bar_bottom, within
    from periguru.perception.uied import UiedDetector

    image = sim_keyboard_phone().screenshot()
    size = (image.shape[1], image.shape[0])
    widgets = UiedDetector().detect(image)
    return image, within(widgets, status_bar_bottom(widgets, size), nav_bar_top(widgets, size)), size
