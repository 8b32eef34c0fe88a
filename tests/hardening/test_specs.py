"""App and task files that would exhaust time or memory: alias bombs, huge repetitions, loops over
loops, huge format widths, deep nesting. Each is a SpecError that names file:line, in time; one
broken file in an added folder leaves the other tasks loadable."""

from __future__ import annotations

import re

import pytest
from hardening_helpers import time_limit

from periguru.sim.errors import SpecError
from periguru.sim.spec import expressions
from periguru.sim.spec.loader import load_app_text
from periguru.sim.spec.yaml_loader import MAX_DEPTH, MAX_VALUES, parse_yaml

WHERE = re.compile(r"^[\w./<>-]+\.yaml:\d+: ")


def laughs(levels: int = 9, width: int = 9) -> str:
    lines = ["a0: &a0 [" + ", ".join(["lol"] * width) + "]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]" for i in range(1, levels)]
    return "\n".join(lines) + "\n"


def merges(levels: int = 40) -> str:
    lines = ["m0: &m0 {k: 1}"]
    lines += [f"m{i}: &m{i}\n  <<: [*m{i - 1}, *m{i - 1}]\n  k{i}: 1" for i in range(1, levels)]
    return "\n".join(lines) + "\n"


YAML_BOMBS = {
    "billion laughs": (laughs(), f"more than {MAX_VALUES} values"),
    "merge-key doubling": (merges(), f"more than {MAX_VALUES} values"),
    "deep lists": ("a: " + "[" * 150 + "]" * 150 + "\n", f"nested more than {MAX_DEPTH} deep"),
    "deep flow mappings": ("a: " + "{b: " * 150 + "1" + "}" * 150 + "\n", f"nested more than {MAX_DEPTH} deep"),
    "very deep lists": ("a: " + "[" * 20_000 + "]" * 20_000 + "\n", "nested"),
    "not YAML": ("a: [unclosed\n  b: {\n", "not valid YAML"),
}


@pytest.mark.parametrize("name", YAML_BOMBS)
def test_a_yaml_bomb_is_a_spec_error_in_time(name):
    text, says = YAML_BOMBS[name]
    with time_limit(), pytest.raises(SpecError, match=says) as caught:
        parse_yaml(text, "bomb.yaml")
    assert WHERE.match(str(caught.value)) and str(caught.value).startswith("bomb.yaml:")


def test_a_few_aliases_still_work():
    data = parse_yaml("nav: &nav {items: [a, b]}\nother: *nav\nmerged:\n  <<: *nav\n  extra: 1\n")
    assert data["other"] == {"items": ["a", "b"]} and data["merged"] == {"items": ["a", "b"], "extra": 1}


EXPRESSIONS = {
    "huge repetition": ("'a' * 1000000000", "more than"),
    "repetition the other way": ("1000000000 * [0]", "more than"),
    "loops over loops": ("len([1 for a in 'x' * 100000 for b in 'x' * 100000])", "more than"),
    "generator over generator": ("sum(1 for a in 'x' * 90000 for b in 'x' * 90000)", "more than"),
    "format width": ("fmt(1, '>999999999')", "width or precision"),
    "format precision": ("fmt(1.5, '.99999f')", "width or precision"),
    "growing replace": ("('a' * 99999).replace('a', 'aaaaaaaaaa')", "more than"),
    "sum of lists": ("sum([[1] * 999 for i in 'x' * 999], [])", "adds numbers|more than"),
    "huge product": ("len(str(99999999999999999999 * 99999999999999999999 * 99999999999999999999))", None),
    "deep expression": ("-" * 500 + "1", "nests"),
    "deep brackets": ("[" * 90 + "]" * 90, "nests|too many nested"),
    "long expression": ("1 + " * 1000 + "1", "characters: at most"),
    "digits to int": ("int('9' * 5000)", "digits|limit"),
}


def app_with(expression: str) -> str:
    return (
        "id: bad\nname: Bad\nstart: home\nstate: {n: 1}\nscreens:\n  home:\n    body:\n"
        f'      - {{type: text, text: "{{{expression}}}"}}\n'
    )


@pytest.mark.parametrize("name", EXPRESSIONS)
def test_a_costly_expression_is_a_spec_error_with_file_and_line(name):
    from periguru.sim.runtime.phone import Phone

    expression, says = EXPRESSIONS[name]
    with time_limit():
        try:
            app = load_app_text(app_with(expression), "bad.yaml")
            Phone(app).render()
        except SpecError as error:
            assert WHERE.match(str(error)), str(error)
            assert str(error).startswith("bad.yaml:8: ")
            if says:
                assert re.search(says, str(error)), str(error)
            return
    assert says is None  # only a bounded one may pass


def test_the_bounds_are_named():
    assert (expressions.MAX_SIZE, expressions.MAX_WORK, expressions.MAX_FORMAT_WIDTH) == (100_000, 1_000_000, 1_000)


BROKEN_TASK_FILES = {
    "broken.yaml": "app: news\ntasks: [unclosed\n",
    "unknown_app.yaml": "app: nowhere\ntasks: []\n",
    "bomb.yaml": laughs(),
    "costly.yaml": "app: news\ntasks:\n  - id: news.costly\n    instruction: x\n    kind: feasible\n"
    "    success: \"'a' * 1000000000 == 'a'\"\n",
}


def test_one_broken_task_file_in_an_added_folder_leaves_the_others(tmp_path, monkeypatch):
    from periguru.sim.tasks import file_tasks, get_task, loader

    for name, text in BROKEN_TASK_FILES.items():
        (tmp_path / name).write_text(text)
    monkeypatch.setenv(loader.TASKS_PATH_VARIABLE, str(tmp_path))
    loader._loaded.cache_clear()
    try:
        with time_limit():
            tasks = file_tasks()
            broken = loader.broken_task_files()
        assert len(tasks) > 50 and get_task("news.open_top_story").app == "news"
        reported = {error.file.rsplit("/", 1)[-1] for error in broken}
        assert {"broken.yaml", "unknown_app.yaml", "bomb.yaml"} <= reported
        with pytest.raises(Exception, match="skipped, broken"):
            get_task("no.such_task")
    finally:
        monkeypatch.delenv(loader.TASKS_PATH_VARIABLE)
        loader._loaded.cache_clear()
