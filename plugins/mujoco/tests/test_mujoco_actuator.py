"""Actuator `mujoco`: the agent's actions as motions of the calibrated arm, with their Outcomes."""

import pytest

from periguru.actions import Back, LongPress, Scroll, Tap, Text
from periguru.elements import Element
from periguru.geometry import Box, Point
from periguru.plugins import get_registry
from periguru.rig.calibration import CalibrationError
from periguru.screen import Screen
from periguru.session import Session
from periguru.sim.runtime.phone import Phone
from periguru_mujoco.calibrate import ensure_calibrated
from periguru_mujoco.rig import rig_of

pytestmark = pytest.mark.slow  # calibrates a rig or runs an episode in a subprocess


@pytest.fixture(scope="module")
def rig_config(tmp_path_factory):
    folder = tmp_path_factory.mktemp("calibration")
    config = {"camera": {"width": 640, "height": 360}, "calibration": {"dir": str(folder)}}
    session = Session(run_dir=folder, phone=Phone("news"), rig=config)
    ensure_calibrated(rig_of(session))
    session.close()
    return config


def start(rig_config, tmp_path, **params):
    session = Session(run_dir=tmp_path, phone=Phone("news"), rig=rig_config)
    actuator = get_registry().create("actuator", {"name": "mujoco", "verify_text": False, **params}, session)
    return session, actuator


def seen(phone) -> Screen:
    """A perceived screen made of the phone's own nodes (the arm is under test here, not perception)."""
    screen = Screen.of_image(phone.screenshot())
    elements = [Element(i + 1, "TextButton", node.bounds) for i, node in enumerate(phone.nodes()) if node.clickable]
    keys = phone.keyboard_keys()
    if keys:
        elements.append(
            Element(
                len(elements) + 1,
                "Keyboard",
                Box(0, min(k.box.y0 for k in keys), phone.width, max(k.box.y1 for k in keys)),
            )
        )
    screen.elements = elements
    return screen


def element_at(screen: Screen, x: float, y: float) -> int:
    hits = [e for e in screen.walk() if e.box.contains(Point(x, y)) and e.cls != "Keyboard"]
    return min(hits, key=lambda e: e.box.area).id


def test_without_a_calibration_the_actuator_refuses_to_start_and_says_how(tmp_path):
    session = Session(run_dir=tmp_path, phone=Phone("news"), rig={"camera": {"width": 160, "height": 90}})
    with pytest.raises(CalibrationError, match=r"periguru calibrate \+rig=mujoco"):
        get_registry().create("actuator", {"name": "mujoco"}, session)


def test_a_tap_through_the_arm_opens_the_article(rig_config, tmp_path):
    session, actuator = start(rig_config, tmp_path)
    screen = seen(session.phone)
    outcome = actuator.perform(Tap(element_at(screen, 540, 1500)), screen)
    assert outcome.ok and outcome.changed and outcome.reason == ""
    assert session.phone.screen_name == "article"
    assert actuator.last_touch.registered
    frame = rig_of(session).capture()  # the arm parks before the picture
    assert rig_of(session).parked and frame.image.shape == (360, 640, 3)

    outcome = actuator.perform(Back(), seen(session.phone))
    assert outcome.ok and outcome.changed and session.phone.screen_name == "home"
    session.close()


def test_an_unreachable_target_is_an_outcome_not_a_crash(rig_config, tmp_path):
    session, actuator = start(rig_config, tmp_path)
    outcome = actuator.perform(Tap(Point(-4000, 1170)), seen(session.phone))
    assert not outcome.ok and outcome.reason == "unreachable" and outcome.changed is False
    assert "cannot reach" in outcome.feedback and session.phone.version == 0
    session.close()


def test_a_touch_too_light_is_reported_missed(rig_config, tmp_path):
    config = {**rig_config, "arm": {"touch_force": 5.0}}  # not part of the calibration's identity
    session, actuator = start(config, tmp_path)
    screen = seen(session.phone)
    outcome = actuator.perform(Tap(element_at(screen, 540, 1500)), screen)
    assert not outcome.ok and outcome.reason == "missed" and "too lightly" in outcome.feedback
    assert session.phone.screen_name == "home"
    session.close()


def test_scroll_is_a_real_swipe(rig_config, tmp_path):
    session, actuator = start(rig_config, tmp_path)
    outcome = actuator.perform(Scroll("down"), seen(session.phone))
    assert outcome.ok and outcome.changed and session.phone.screen_name == "home"
    assert not any(line.startswith("tap") for line in session.phone.log)
    session.close()


def open_keyboard(actuator, phone):
    screen = seen(phone)
    assert actuator.perform(Text("hi"), screen).reason == "no_keyboard"
    outcome = actuator.perform(Tap(element_at(screen, 1006, 146)), screen)  # the search button
    assert outcome.ok and outcome.changed
    field = next(n for n in phone.nodes() if n.cls.endswith("EditText"))
    if not phone.keyboard_visible:
        screen = seen(phone)
        actuator.perform(Tap(element_at(screen, *field.bounds.center.to_list())), screen)
    assert phone.keyboard_visible
    return field


def typed_text(phone) -> str:
    return next(n for n in phone.nodes() if n.cls.endswith("EditText")).text


def test_text_types_on_the_keyboard_it_sees_with_shift_and_symbols(rig_config, tmp_path):
    precise = {**rig_config, "arm": {"repeatability_deg": 0.2, "backlash_deg": 0.1}}  # better servos
    session, actuator = start(precise, tmp_path)
    phone = session.phone
    field = open_keyboard(actuator, phone)
    outcome = actuator.perform(Text("Ocean 2"), seen(phone))
    assert outcome.ok and outcome.changed, outcome.feedback
    assert typed_text(phone) == "Ocean 2"
    assert phone.keyboard_page == "letters"  # it went back from the symbols
    outcome = actuator.perform(LongPress(element_at(seen(phone), *field.bounds.center.to_list())), seen(phone))
    assert outcome.reason in ("", "nothing_changed")
    session.close()


def test_text_checks_the_field_through_the_camera_and_says_when_a_key_was_missed(rig_config, tmp_path):
    session, actuator = start(rig_config, tmp_path, verify_text=True)  # DOFBOT-class servos: +-1 deg
    phone = session.phone
    open_keyboard(actuator, phone)
    outcome = actuator.perform(Text("Ocean"), seen(phone))
    assert outcome.ok and outcome.changed
    if typed_text(phone).lower() == "ocean":
        assert outcome.feedback == ""
    else:  # a key was missed: the camera sees it
        assert "does not show it" in outcome.feedback, (typed_text(phone), outcome.feedback)
    session.close()


def test_text_corrects_what_the_camera_reads_wrong_in_the_field(rig_config, tmp_path):
    precise = {**rig_config, "arm": {"repeatability_deg": 0.2, "backlash_deg": 0.1}}  # no slip of its own
    session, actuator = start(precise, tmp_path, verify_text=True)
    phone = session.phone
    open_keyboard(actuator, phone)
    phone.press_key("x")  # a key an earlier Text() hit by mistake
    outcome = actuator.perform(Text("Ocean"), seen(phone))
    assert outcome.ok and outcome.changed, outcome.feedback
    assert typed_text(phone) == "Ocean", outcome.feedback  # deleted back to the start, typed again
    session.close()

    session, actuator = start(precise, tmp_path, verify_text=True, correct_text=0)
    phone = session.phone
    open_keyboard(actuator, phone)
    phone.press_key("x")
    actuator.perform(Text("Ocean"), seen(phone))
    assert typed_text(phone) == "xOcean"
    session.close()
