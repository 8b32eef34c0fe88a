"""The knn retriever over the built-in case database and over a case file of one's own."""

import pytest

from periguru.errors import PeriguruError
from periguru.plugins import get_registry
from periguru.retrievers.case_db import built_in_path, load_cases
from periguru.retrievers.case_steps import CaseStep, parse_case_step
from periguru.retrievers.knn import KnnRetriever


@pytest.mark.slow
def test_the_nearest_solved_task_comes_back_with_its_steps():
    examples = get_registry().create("retriever", {"name": "knn"}).nearest("Turn on Wi-Fi", "settings")
    assert [e.instruction for e in examples] == ["Turn on Bluetooth"]
    assert examples[0].steps == ['Tap "Bluetooth"', "Finish"]
    assert 0 < examples[0].score <= 1.1


def test_words_in_other_forms_still_find_their_case():
    assert KnnRetriever().nearest("play the 3rd song")[0].instruction == "Play the first song"


def test_nothing_similar_gives_no_example():
    assert KnnRetriever().nearest("xyzzy plugh") == []
    assert KnnRetriever().nearest("   ") == []


def test_the_same_app_breaks_a_tie_and_the_same_task_is_never_returned(tmp_path):
    path = tmp_path / "cases.yaml"
    path.write_text(
        "cases:\n"
        "  - {app: mail, instruction: Open the inbox, steps: ['Tap \"Inbox\"', Finish]}\n"
        "  - {app: chat, instruction: Open the inbox, steps: ['Tap \"Chats\"', Finish]}\n"
        "  - {app: chat, instruction: Open the archive, steps: ['Tap \"Archive\"', Finish]}\n"
    )
    retriever = KnnRetriever(cases=str(path), k=3, min_score=0.0)
    assert [e.app for e in retriever.nearest("open the inbox please", "chat")][:2] == ["chat", "mail"]
    assert [e.instruction for e in retriever.nearest("Open the inbox")] == ["Open the archive"]


def test_a_broken_case_file_says_which_case_and_step(tmp_path):
    path = tmp_path / "cases.yaml"
    path.write_text("cases:\n  - {app: a, instruction: Do it, steps: ['Tap Settings']}\n")
    with pytest.raises(PeriguruError, match=r"case 1, step 1: .*double quotes"):
        KnnRetriever(cases=str(path))
    with pytest.raises(PeriguruError, match="does not exist"):
        KnnRetriever(cases=str(tmp_path / "missing.yaml"))


def test_every_built_in_step_is_in_the_step_language():
    cases = load_cases(built_in_path())
    assert len(cases) >= 40
    assert all(parse_case_step(step) for case in cases for step in case.steps)
    assert parse_case_step('Long_press "Photo 2"') == CaseStep("Long_press", "Photo 2")
    assert str(parse_case_step("scroll Down")) == "Scroll down"


@pytest.mark.slow
def test_solved_suite_tasks_become_cases_written_by_what_was_touched():
    from periguru.sim.tasks import load_suite

    retriever = KnnRetriever(include_task_suites=True, k=3)
    task = load_suite("single")[0]
    suite_cases = [c for c in retriever.cases if c.id]
    assert len(suite_cases) >= 20
    own = next(c for c in suite_cases if c.id == task.id)
    assert own.steps[-1] == "Finish" and all(parse_case_step(s) for s in own.steps)
    assert own.steps[0].startswith(('Tap "', 'Long_press "', "Scroll", "Back"))
    assert task.instruction not in [e.instruction for e in retriever.nearest(task.instruction, task.app)]
