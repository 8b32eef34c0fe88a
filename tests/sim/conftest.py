"""Fixtures for the simulated-phone tests."""

import pytest
import sim_helpers


@pytest.fixture(scope="session")
def notes_app():
    return sim_helpers.notes_app()


@pytest.fixture(scope="session")
def notes_tasks(notes_app):
    return sim_helpers.notes_tasks(notes_app)
