"""A malformed app or task file fails with the file, the line and what is wrong."""

import pytest
from sim_helpers import doc_block

from periguru.errors import PeriguruError
from periguru.sim.errors import SpecError
from periguru.sim.spec.loader import load_app_file, load_app_text
from periguru.sim.tasks import load_task_text

APP = """\
id: tiny
name: Tiny
start: home
state:
  query: ""
  on: false
screens:
  home:
    toolbar: {title: Tiny, actions: [{icon: search, desc: Search, on_tap: [{go: other}]}]}
    body:
      - {type: text, text: "Hello {query}"}
      - {type: switch, label: Power, var: on}
  other:
    body: []
"""


def error_of(text: str, file: str = "tiny.yaml") -> SpecError:
    with pytest.raises(SpecError) as info:
        load_app_text(text, file)
    return info.value


def test_the_reference_app_loads():
    app = load_app_text(APP, "tiny.yaml")
    assert list(app.screens) == ["home", "other"]


@pytest.mark.parametrize(
    "old, new, line, words",
    [
        ("{type: text, text:", "{type: txet, text:", 11, "unknown widget type 'txet'"),
        ("icon: search,", "icon: serch,", 9, "unknown icon 'serch'"),
        ("{go: other}", "{go: elsewhere}", 9, "unknown screen 'elsewhere'"),
        ("var: on}", "var: power}", 12, "'power' is not a state variable"),
        ('"Hello {query}"', '"Hello {qurey}"', 11, "unknown name 'qurey'"),
        ('"Hello {query}"', '"Hello {query"', 11, "unclosed '{'"),
        ("label: Power,", "lable: Power,", 12, "unknown key 'lable'"),
        ("start: home", "start: hom", 3, "unknown screen 'hom'"),
        ("  home:\n    toolbar", "  home:\n    tolbar", 9, "unknown key 'tolbar'"),
    ],
)
def test_mistakes_name_the_line_and_the_problem(old, new, line, words):
    assert old in APP
    error = error_of(APP.replace(old, new, 1))
    assert error.file == "tiny.yaml"
    assert error.line == line, str(error)
    assert words in str(error)
    assert str(error).startswith(f"tiny.yaml:{line}: ")


def test_broken_yaml_reports_its_line():
    error = error_of(APP.replace("screens:", "screens: [", 1))
    assert error.line > 0 and "not valid YAML" in str(error)


def test_duplicate_keys_are_caught():
    error = error_of(APP.replace("  other:\n", "  home:\n", 1))
    assert "duplicate key 'home'" in str(error) and error.line == 13


def test_expressions_cannot_escape():
    for source in ("__import__('os')", "query.__class__", "open('x')", "(lambda: 1)()"):
        error = error_of(APP.replace('"Hello {query}"', '"{' + source + '}"', 1))
        assert error.line == 11, source


def test_the_file_name_must_be_the_app_id(tmp_path):
    path = tmp_path / "other_name.yaml"
    path.write_text(APP)
    with pytest.raises(SpecError) as info:
        load_app_file(path)
    assert str(path) in str(info.value) and "must equal the file name" in str(info.value)


def test_an_unreadable_file_is_a_clear_error(tmp_path):
    with pytest.raises(SpecError) as info:
        load_app_file(tmp_path / "missing.yaml")
    assert "cannot read the file" in str(info.value)


TASKS = """\
app: notes
tasks:
  - id: notes.open_second
    instruction: Open the second note
    kind: single
    success: "screen == 'note'"
    solution:
      - tap: {list: notes, index: 1}
"""


@pytest.mark.parametrize(
    "old, new, line, words",
    [
        ("kind: single", "kind: multi", 5, "at least two steps"),
        ("kind: single", "kind: singel", 5, "kind is single or multi"),
        ("screen == 'note'", "scren == 'note'", 6, "unknown name 'scren'"),
        ("- tap: {list: notes, index: 1}", "- tap: {lst: notes}", 8, "unknown selector key 'lst'"),
        ("- tap: {list: notes, index: 1}", "- swipe: left", 8, "unknown step 'swipe'"),
        ("id: notes.open_second", "id: open_second", 3, "a task id is <app>.<name>"),
        ("    solution:", "    optimal_steps: 3\n    solution:", 7, "optimal_steps is 3 but the solution has 1"),
    ],
)
def test_task_file_mistakes(notes_app, old, new, line, words):
    assert old in TASKS
    with pytest.raises(SpecError) as info:
        load_task_text(TASKS.replace(old, new, 1), "notes_tasks.yaml", app=notes_app)
    assert info.value.line == line, str(info.value)
    assert words in str(info.value)
    assert str(info.value).startswith(f"notes_tasks.yaml:{line}: ")


def test_a_task_file_for_an_unknown_app_says_so():
    with pytest.raises(SpecError) as info:
        load_task_text(TASKS.replace("app: notes", "app: nosuchapp"), "t.yaml")
    assert info.value.line == 1 and "unknown app 'nosuchapp'" in str(info.value)


def test_spec_errors_are_user_facing_errors():
    assert issubclass(SpecError, PeriguruError)


def test_doc_example_is_what_the_tests_use():
    assert "id: notes" in doc_block("Example: an app")
