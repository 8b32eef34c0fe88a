"""Leaving screens from effects, closing pop-ups with their keyboard, tasks that start deeper in an
app (a back stack, values set from expressions) and in their own theme."""

import pytest
from sim_helpers import find, tap_node, type_text

from periguru.errors import PeriguruError
from periguru.sim.errors import SpecError
from periguru.sim.runtime.phone import Phone
from periguru.sim.spec.loader import load_app_text
from periguru.sim.tasks import Task, load_suite, load_task_text
from periguru.sim.tasks.replay import replay

DEEP = """\
id: deep
name: Deep
start: first
state:
  note: ""
  saved: ""
modals:
  quit:
    style: dialog
    title: Quit?
    buttons:
      - {label: Stay}
      - {label: Quit, id: quit, on_tap: [back]}
screens:
  first:
    toolbar: {title: First}
    body:
      - {type: button, id: open_second, label: Second, on_tap: [{go: second}]}
  second:
    toolbar: {title: Second, nav: back}
    body:
      - {type: button, id: open_third, label: Third, on_tap: [{go: third}]}
  third:
    toolbar: {title: Third, nav: back}
    body:
      - {type: text_field, id: note, var: note, hint: Note}
      - {type: button, id: save, label: Save, on_tap: [{set: {saved: note}}, back]}
      - {type: button, id: ask, label: Leave, on_tap: [{open: quit}]}
"""


@pytest.fixture(scope="module")
def deep_app():
    return load_app_text(DEEP, "deep.yaml")


def on_third(app) -> Phone:
    phone = Phone(app)
    tap_node(phone, id="open_second")
    tap_node(phone, id="open_third")
    assert phone.state["stack"] == ["first", "second", "third"]
    return phone


def test_a_back_effect_in_a_dialog_closes_it_and_leaves_the_screen(deep_app):
    phone = on_third(deep_app)
    tap_node(phone, id="ask")
    assert phone.state["modal"] == "quit"
    tap_node(phone, id="quit")
    assert phone.state["modal"] is None
    assert phone.state["stack"] == ["first", "second"]


def test_a_back_effect_with_the_keyboard_up_hides_it_and_leaves_the_screen(deep_app):
    phone = on_third(deep_app)
    tap_node(phone, id="note")
    type_text(phone, "milk")
    assert phone.keyboard_visible
    tap_node(phone, id="save")
    assert phone.state["saved"] == "milk"
    assert not phone.keyboard_visible and phone.state["focus"] is None
    assert phone.state["stack"] == ["first", "second"]


def test_the_toolbar_arrow_leaves_the_screen_even_with_the_keyboard_up(deep_app):
    phone = on_third(deep_app)
    tap_node(phone, id="note")
    assert phone.keyboard_visible
    tap_node(phone, desc="Navigate up")
    assert phone.screen_name == "second" and not phone.keyboard_visible


def test_the_system_back_button_still_closes_one_thing_per_press(deep_app):
    phone = on_third(deep_app)
    tap_node(phone, id="note")
    phone.back()
    assert not phone.keyboard_visible and phone.screen_name == "third"
    tap_node(phone, id="ask")
    phone.back()
    assert phone.state["modal"] is None and phone.screen_name == "third"
    phone.back()
    assert phone.screen_name == "second"


def test_a_back_effect_at_the_bottom_of_the_stack_only_closes_the_overlays():
    app = load_app_text(DEEP.replace("start: first", "start: third"), "deep.yaml")
    phone = Phone(app)
    tap_node(phone, id="ask")
    tap_node(phone, id="quit")
    assert phone.state["modal"] is None and phone.state["stack"] == ["third"]


def test_posting_after_typing_returns_to_the_timeline():
    phone = Phone("chirp")
    tap_node(phone, desc="New post")
    tap_node(phone, id="compose_field")
    type_text(phone, "Hello there")
    tap_node(phone, id="post_button")
    assert phone.screen_name == "home" and phone.state["stack"] == ["home"]
    assert not phone.keyboard_visible
    assert phone.state["posts"][0]["text"] == "Hello there"
    assert phone.state["toast"] == "Your post was sent"


def test_quitting_a_lesson_from_its_dialog_returns_to_the_lessons():
    phone = Phone("lingo")
    tap_node(phone, list="lessons", index=0)
    assert phone.screen_name == "lesson"
    tap_node(phone, desc="Quit lesson")
    tap_node(phone, text="Quit")
    assert phone.screen_name == "home" and phone.state["modal"] is None


@pytest.mark.parametrize("button", ["Create", "Cancel"])
def test_closing_a_pop_up_whose_field_had_focus_closes_the_keyboard(button):
    phone = Phone("flashcards")
    tap_node(phone, desc="New deck")
    tap_node(phone, id="new_deck_name")
    type_text(phone, "Verbs")
    assert phone.keyboard_visible and phone.state["focus"] == "new_deck_name"
    tap_node(phone, text=button)
    assert phone.state["modal"] is None
    assert not phone.keyboard_visible and phone.state["focus"] is None
    assert not [n for n in phone.nodes() if n.vins == "Keyboard"]
    assert any(d["name"] == "Verbs" for d in phone.state["decks"]) == (button == "Create")


BACK_TASK = """\
app: news
tasks:
  - id: news.back_to_front_page
    instruction: Go back to the front page
    kind: single
    tags: [back]
    start: [home, article]
    set: {current: "find(articles, 'a2')"}
    theme: ocean-dark
    success: "screen == 'home'"
    solution:
      - back
"""


def test_a_task_can_start_on_a_back_stack_with_values_set_from_data():
    (task,) = load_task_text(BACK_TASK, "extra_tasks.yaml")
    assert task.start == ["home", "article"]
    phone = task.new_phone()
    assert phone.state["stack"] == ["home", "article"]
    assert phone.state["current"]["id"] == "a2"
    assert find(phone, text_contains="charge in five minutes")
    assert not task.is_solved(phone)
    assert replay(task, phone)
    assert phone.state["stack"] == ["home"]


def test_a_one_step_back_task_holds_at_another_size_and_theme():
    (task,) = load_task_text(BACK_TASK, "extra_tasks.yaml")
    phone = task.new_phone(theme="sand-compact", size=(720, 1600), seed=3)
    assert not task.is_solved(phone) and replay(task, phone)


def test_a_task_has_its_own_theme_unless_the_caller_picks_one():
    (task,) = load_task_text(BACK_TASK, "extra_tasks.yaml")
    assert task.theme == "ocean-dark" and task.to_dict()["theme"] == "ocean-dark"
    assert task.new_phone().theme_name == "ocean-dark"
    assert task.new_phone(theme="light").theme_name == "light"
    (plain,) = load_task_text(BACK_TASK.replace("    theme: ocean-dark\n", ""), "extra_tasks.yaml")
    assert plain.theme is None and plain.new_phone().theme_name == "light"


def test_generated_tasks_are_plain_tasks_with_a_theme():
    generated = load_suite("generated")[:3]
    for task in generated:
        assert type(task) is Task and task.theme
        assert task.new_phone().theme_name == task.theme


@pytest.mark.parametrize(
    "old, new, line, words",
    [
        ("start: [home, article]", "start: [home, articel]", 7, "no screen 'articel'"),
        ("start: [home, article]", "start: []", 7, "start is a screen name or a list"),
        (
            "set: {current: \"find(articles, 'a2')\"}",
            "set: {currant: \"find(articles, 'a2')\"}",
            8,
            "'currant' is not a state variable",
        ),
        (
            "set: {current: \"find(articles, 'a2')\"}",
            "set: {current: \"find(articels, 'a2')\"}",
            8,
            "unknown name 'articels'",
        ),
        ("theme: ocean-dark", "theme: neon", 9, "unknown theme 'neon'"),
    ],
)
def test_start_set_and_theme_mistakes_name_the_line(old, new, line, words):
    assert old in BACK_TASK
    with pytest.raises(SpecError) as info:
        load_task_text(BACK_TASK.replace(old, new), "extra_tasks.yaml")
    assert info.value.line == line, str(info.value)
    assert words in str(info.value)


def test_a_phone_starts_on_a_back_stack():
    phone = Phone("news", start=["home", "settings"])
    assert phone.screen_name == "settings"
    phone.back()
    assert phone.screen_name == "home"
    with pytest.raises(PeriguruError, match="no screen 'nope'"):
        Phone("news", start=["home", "nope"])
    with pytest.raises(PeriguruError, match="non-empty list"):
        Phone("news", start=[])
