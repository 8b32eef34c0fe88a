"""The examples in docs/app-spec.md load, and their tasks replay as pixel touches."""

from periguru.sim.tasks.replay import replay


def test_the_example_app_loads(notes_app):
    assert notes_app.id == "notes"
    assert set(notes_app.screens) == {"home", "note", "settings"}
    assert set(notes_app.modals) == {"note_menu", "confirm_delete"}


def test_every_example_task_is_false_at_start_and_solved_by_its_reference(notes_tasks):
    assert [t.id for t in notes_tasks] == ["notes.open_second", "notes.pin_trip", "notes.search_milk", "notes.sync_off"]
    for task in notes_tasks:
        phone = task.new_phone(theme="ocean-dark", size=(720, 1600), seed=5)
        assert not task.is_solved(phone), task.id
        assert replay(task, phone), task.id


def test_the_task_format_block_loads_and_replays(notes_app):
    from sim_helpers import doc_block

    from periguru.sim.tasks import load_task_text

    (task,) = load_task_text(doc_block("Task file"), "notes_tasks.yaml", app=notes_app)
    task.spec = notes_app
    phone = task.new_phone()
    assert phone.theme_name == "dark" and phone.state["current"]["id"] == "n2"
    assert phone.state["pinned"] == [] and phone.screen_name == "home"
    assert not task.is_solved(phone) and replay(task, phone)
