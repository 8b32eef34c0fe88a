"""Helpers for the simulated-phone tests: real phones, real touches, no mocks."""

from __future__ import annotations

from pathlib import Path

from periguru.sim.runtime.keyboard import find_key, plan_typing
from periguru.sim.runtime.node import walk_all
from periguru.sim.runtime.phone import Phone
from periguru.sim.spec.loader import load_app_text
from periguru.sim.tasks import load_task_text
from periguru.sim.tasks.selectors import select

DOC = Path(__file__).resolve().parents[2] / "docs" / "app-spec.md"


def doc_block(title: str) -> str:
    """The first ```yaml block after a heading of docs/app-spec.md."""
    text = DOC.read_text(encoding="utf-8")
    section = text.split(f"## {title}", 1)[1]
    return section.split("```yaml", 1)[1].split("```", 1)[0]


def find(phone: Phone, **selector):
    node = select(phone.hierarchy(), selector)
    assert node is not None, f"nothing matches {selector} on {phone.screen_name}"
    return node


def tap_node(phone: Phone, **selector):
    c = find(phone, **selector).bounds.center
    phone.tap(c.x, c.y)


def type_text(phone: Phone, text: str):
    """Type on the soft keyboard, key by key, as touches."""
    for code in plan_typing(text, phone.keyboard_page, phone.keyboard_shift):
        key = find_key(phone.keyboard_keys(), code)
        phone.tap(key.box.center.x, key.box.center.y)


def all_nodes(phone: Phone):
    return list(walk_all(phone.hierarchy()))


def notes_app():
    return load_app_text(doc_block("Example: an app"), "notes.yaml")


def notes_tasks(app):
    tasks = load_task_text(doc_block("Example: a task file"), "notes_tasks.yaml", app=app)
    for task in tasks:
        task.spec = app
    return tasks
