"""Third-party loggers stay at WARNING unless asked for, and a library's own console handler gives
way to the root's, so that nothing prints twice."""

import logging

import pytest

from periguru.logging_policy import asked_for, quiet_third_party_loggers


@pytest.fixture
def root_prints():
    """The root logger with one console handler, as Hydra's job logging leaves it; restored after."""
    root, library = logging.getLogger(), logging.getLogger("LiteLLM")
    saved = [(logger, logger.handlers[:], logger.level) for logger in (root, library)]
    root.handlers[:] = [logging.StreamHandler()]
    root.setLevel(logging.INFO)
    yield root
    for logger, handlers, level in saved:
        logger.handlers[:] = handlers
        logger.setLevel(level)


class LevelRoutingStreamHandler(logging.StreamHandler):
    """Like the console handler litellm's import adds to its loggers."""


def test_a_library_speaks_from_warning_up_through_the_root_only(root_prints, tmp_path):
    library = logging.getLogger("LiteLLM")
    library.addHandler(LevelRoutingStreamHandler())
    library.addHandler(kept := logging.FileHandler(tmp_path / "library.log"))
    quiet_third_party_loggers(verbose=False)
    assert not library.isEnabledFor(logging.INFO) and library.isEnabledFor(logging.WARNING)
    assert library.handlers == [kept] and library.propagate
    kept.close()


def test_asking_for_a_family_opens_all_its_loggers_and_only_them(root_prints):
    quiet_third_party_loggers(verbose="litellm")
    assert logging.getLogger("LiteLLM Router").isEnabledFor(logging.DEBUG)
    assert not logging.getLogger("httpx").isEnabledFor(logging.INFO)
    quiet_third_party_loggers(verbose=False)
    assert not logging.getLogger("LiteLLM Router").isEnabledFor(logging.INFO)


def test_a_library_s_own_stricter_level_stays():
    logger = logging.getLogger("RapidOCR")
    saved = logger.level
    logger.setLevel(logging.ERROR)
    try:
        quiet_third_party_loggers(verbose=False)
        assert logger.level == logging.ERROR
    finally:
        logger.setLevel(saved)


def test_what_hydra_verbose_values_ask_for():
    assert asked_for(True) is None and asked_for(False) == set()
    assert {"LiteLLM", "LiteLLM Proxy", "litellm"} <= asked_for("litellm")
    assert asked_for(["httpx", "mypackage"]) == {"httpx", "httpcore", "mypackage"}
