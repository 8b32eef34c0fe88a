"""Effect values (expression, record literal or template) and what a spec mistake that only shows on a
running phone says."""

import pytest
from sim_helpers import find, tap_node

from periguru.sim.errors import SpecError
from periguru.sim.runtime.phone import Phone
from periguru.sim.spec.expressions import Expr, Template
from periguru.sim.spec.loader import compile_value, load_app_text
from periguru.sim.spec.model import Const

KNOWN = frozenset({"item", "posts", "qty", "n", "draft"})


@pytest.mark.parametrize(
    "raw, kind",
    [
        ("item.id", Expr),
        ("{'id': item.id, 'qty': qty}", Expr),
        ("[{'id': 'p9', 'text': draft}] + posts", Expr),
        ("{'a': {'b': qty}}", Expr),
        ("{item.id}", Template),
        ("Order {n} placed", Template),
        ("{ {'id': item.id} }", Template),
        ("{'yes' if qty else 'no'}", Template),
        (3, Const),
        ({"id": "a1"}, Const),
    ],
)
def test_which_strings_are_expressions_and_which_templates(raw, kind):
    assert type(compile_value(raw, "t.yaml", 1, KNOWN)) is kind


@pytest.mark.parametrize(
    "raw, value",
    [
        ("{'id': item.id, 'qty': qty}", {"id": "x1", "qty": 2}),
        ("{ {'id': item.id, 'qty': qty} }", {"id": "x1", "qty": 2}),
        ("[{'id': 'p9'}] + posts", [{"id": "p9"}, {"id": "p1"}]),
        ("{item.id}", "x1"),
        ("{qty}", 2),
        ("Order {n} placed", "Order 7 placed"),
    ],
)
def test_values_evaluate_to_records_lists_and_text(raw, value):
    ns = {"item": {"id": "x1"}, "qty": 2, "posts": [{"id": "p1"}], "n": 7, "draft": ""}
    assert compile_value(raw, "t.yaml", 1, KNOWN).evaluate(ns) == value


CART = """\
id: cart
name: Cart
start: home
data:
  products: [{id: tea, name: Tea}, {id: jam, name: Jam}]
state:
  cart: []
  qty: 2
screens:
  home:
    body:
      - type: list
        id: products
        items: products
        item: {title: "{item.name}"}
        on_tap: [{append: {cart: "{'id': item.id, 'qty': qty}"}}]
"""


def test_a_plain_record_literal_in_an_effect_appends_a_record():
    phone = Phone(load_app_text(CART, "cart.yaml"))
    tap_node(phone, list="products", index=1)
    assert phone.state["cart"] == [{"id": "jam", "qty": 2}]


def test_a_mistake_in_a_record_literal_names_the_line_and_the_unknown_name():
    with pytest.raises(SpecError) as info:
        load_app_text(CART.replace("'qty': qty}", "'qty': qtty}"), "cart.yaml")
    assert info.value.line == 16 and "unknown name 'qtty'" in str(info.value)


BROKEN = """\
id: broken
name: Broken
start: home
state:
  notes: []
  kind: nope
screens:
  home:
    body:
      - {type: text, text: "First: {notes[0].title}"}
  other:
    body:
      - {type: icon, icon: "{kind}"}
"""


def test_an_expression_that_fails_on_the_current_state_names_line_expression_values_and_screen():
    phone = Phone(load_app_text(BROKEN, "broken.yaml"))
    with pytest.raises(SpecError) as info:
        phone.screenshot()
    message = str(info.value)
    assert message.startswith("broken.yaml:10: cannot evaluate `notes[0].title`: IndexError")
    assert "(where notes = [])" in message and "[drawing screen 'home']" in message


def test_an_unknown_icon_from_a_template_names_the_screen():
    phone = Phone(load_app_text(BROKEN, "broken.yaml"), start="other")
    with pytest.raises(SpecError) as info:
        phone.hierarchy()
    assert info.value.file == "broken.yaml" and info.value.line == 11
    assert "cannot draw screen 'other': unknown icon 'nope'" in str(info.value)


def test_every_screen_of_every_app_renders_from_its_initial_state():
    from periguru.sim.spec.apps import app_ids, get_app

    for app in app_ids():
        for screen in get_app(app).screens:
            assert Phone(app, start=screen, size=(720, 1600)).hierarchy(), f"{app}/{screen}"


def test_the_news_article_screen_renders_without_an_article():
    phone = Phone("news", start="article")
    assert phone.state["current"] is None
    assert find(phone, id="follow_button")
    assert phone.screenshot().std() > 10


def test_predicates_read_data_that_phone_state_leaves_out():
    from periguru.sim.tasks import load_task_text

    (task,) = load_task_text(
        """\
app: news
tasks:
  - id: news.data_check
    instruction: Open the settings screen
    kind: single
    success: "screen == 'settings' and len(articles) > 3"
    solution:
      - tap: {desc: Settings}
""",
        "t.yaml",
    )
    phone = Phone("news", start="settings")
    assert task.is_solved(phone)
    assert "articles" not in phone.state and "articles" in phone.app.data
