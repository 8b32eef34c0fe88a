import pytest
from hypothesis import given
from hypothesis import strategies as st

from periguru.actions import (
    GRID_AREAS,
    ActionParseError,
    Back,
    Cell,
    Finish,
    LongPress,
    Scroll,
    Tap,
    Text,
    action_from_dict,
    action_to_dict,
    format_action,
    parse_action,
)
from periguru.geometry import Point

ids = st.integers(min_value=0, max_value=10_000)
coordinates = st.floats(min_value=0, max_value=5000, allow_nan=False, allow_infinity=False)
targets = st.one_of(
    ids, st.builds(Point, coordinates, coordinates), st.builds(Cell, st.integers(1, 200), st.sampled_from(GRID_AREAS))
)
actions = st.one_of(
    st.builds(Tap, targets),
    st.builds(LongPress, targets),
    st.builds(Text, st.text(min_size=1)),
    st.builds(Scroll, st.sampled_from(["up", "down", "left", "right"]), st.one_of(st.none(), ids)),
    st.just(Back()),
    st.just(Finish()),
)


@pytest.mark.slow
@given(actions)
def test_print_then_parse_is_the_identity(action):
    assert parse_action(format_action(action)) == action


@given(actions)
def test_the_call_survives_the_answer_format_around_it(action):
    reply = (
        f"Observation: a list of articles.\nThought: next I tap something.\n"
        f"Action: do it\nFunction: {format_action(action)}\n"
    )
    assert parse_action(reply) == action


@given(actions)
def test_json_round_trip(action):
    assert action_from_dict(action_to_dict(action)) == action


@pytest.mark.parametrize(
    "reply, expected",
    [
        ("Tap(5)", Tap(5)),
        ("tap(5)", Tap(5)),
        ("TAP( 5 )", Tap(5)),
        ("Tap(id=5)", Tap(5)),
        ("Tap(id: 5)", Tap(5)),
        ("Tap('5')", Tap(5)),
        ("Tap(element 5)", Tap(5)),
        ("Tap(#5)", Tap(5)),
        ("click(5)", Tap(5)),
        ("```python\nTap(5)\n```", Tap(5)),
        ("I will press the search icon.\n\nFunction: `Tap(12)`", Tap(12)),
        ("**Function:** Tap(3)", Tap(3)),
        ("Thought: maybe tap(3), but no.\nFunction: Tap(4)", Tap(4)),
        ("Long_press(7)", LongPress(7)),
        ("long_press(id=7)", LongPress(7)),
        ("LongPress(7)", LongPress(7)),
        ('Text("hello world")', Text("hello world")),
        ("Text('hello world')", Text("hello world")),
        ('text(text="Lisbon")', Text("Lisbon")),
        ("Text(hello world)", Text("hello world")),
        ('Text("a, b (c)")', Text("a, b (c)")),
        ('Text("say \\"hi\\"")', Text('say "hi"')),
        ('type("milk")', Text("milk")),
        ("Scroll(down)", Scroll("down")),
        ('Scroll("UP")', Scroll("up")),
        ('scroll(direction="left")', Scroll("left")),
        ('Scroll("down", 4)', Scroll("down", 4)),
        ("swipe(downwards)", Scroll("down")),
        ("Back()", Back()),
        ("back()", Back()),
        ("Function: Back", Back()),
        ("Finish()", Finish()),
        ("FINISH", Finish()),
        ("Function: FINISH()", Finish()),
        ("The task is complete.\nFunction: Finish", Finish()),
        ("Tap(x=540, y=1200)", Tap(Point(540, 1200))),
        ("Tap(540, 1200)", Tap(Point(540, 1200))),
        ('Tap(12, "top-left")', Tap(Cell(12, "top-left"))),
        ("tap(12, top left)", Tap(Cell(12, "top-left"))),
        ('Tap(area=7, subarea="center")', Tap(Cell(7, "center"))),
        ('Tap(id=12, area="top-left")', Tap(Cell(12, "top-left"))),
        ('Tap(12, area="top-left")', Tap(Cell(12, "top-left"))),
        ('Text("Function: Tap(3)")', Text("Function: Tap(3)")),
    ],
)
def test_parses_what_llms_write(reply, expected):
    assert parse_action(reply) == expected


@pytest.mark.parametrize(
    "reply, says",
    [
        ("", "empty"),
        ("I am not sure what to do.", "no function call"),
        ("Tap()", "needs the id"),
        ("Tap(the blue button)", "must be a number"),
        ("Scroll(sideways)", "direction"),
        ("Tap(5", "not closed"),
        ('Tap(3, "somewhere")', "sub-area"),
        ("Text()", "words to type"),
    ],
)
def test_unusable_replies_say_what_is_wrong(reply, says):
    with pytest.raises(ActionParseError, match=says):
        parse_action(reply)
