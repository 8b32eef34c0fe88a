"""The examples in docs/app-spec.md load, and their tasks replay as pixel touches."""
from periguru.sim.replay import replay


def test_the_example_app_loads(notes_app):
    assert notes_app.id == "notes"
    assert set(notes_app.screens) == {"home", "note", "settings"}
    assert set(notes_app.modals) == {"note_menu", "confirm_delete"}


def test_every_example_task_is_false_at_start_and_solved_by_its_reference(notes_tasks):
    assert [t.id for t in notes_tasks] == ["notes.open_second", "notes.pin_trip", "notes.search_milk",
                                           "notes.sync_off"]
    for task in notes_tasks:
        phone = task.new_phone(theme="ocean-dark", size=(720, 1600), seed=5)
        assert not task.is_solved(phone), task.id
        assert replay(task, phone), task.id
