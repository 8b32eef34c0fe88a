"""A pytest plugin the project's own tests load (`-p periguru.pytest_isolation` in pyproject.toml):
every test gets its own reply cache, so a reply recorded by one test, or by the user's own runs in
~/.cache/periguru, never answers another test's prompt; and its own rig calibration directory, so that
no test reads or overwrites a calibration of the user's."""

import pytest

from .llms.reply_cache import CACHE_DIR_VARIABLE
from .rig.calibration import CALIBRATION_DIR_VARIABLE


@pytest.fixture(autouse=True)
def private_reply_cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv(CACHE_DIR_VARIABLE, str(tmp_path_factory.mktemp("replies")))


@pytest.fixture(autouse=True)
def private_calibration_dir(tmp_path_factory, monkeypatch):
    monkeypatch.setenv(CALIBRATION_DIR_VARIABLE, str(tmp_path_factory.mktemp("calibration")))
