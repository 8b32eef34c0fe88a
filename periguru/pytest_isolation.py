"""A pytest plugin the project's own tests load (`-p periguru.pytest_isolation` in pyproject.toml):
every test gets its own reply cache, so a reply recorded by one test, or by the user's own runs in
~/.cache/periguru, never answers another test's prompt."""
import pytest

from .llms.reply_cache import CACHE_DIR_VARIABLE


@pytest.fixture(autouse=True)
def private_reply_cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv(CACHE_DIR_VARIABLE, str(tmp_path_factory.mktemp("replies")))
