"""Keys, lazy import and the shipped configs of the litellm plugin."""

import subprocess
import sys

import pytest
from hydra import compose, initialize_config_module

from periguru.errors import PeriguruError
from periguru.plugins import get_registry
from periguru_litellm.backend import LitellmLlm

CONFIGS = ["litellm", "gpt-4o", "gpt-4-vision-preview", "local-openai", "claude", "gemini"]


@pytest.mark.parametrize(
    "model, variable",
    [
        ("gpt-4o", "OPENAI_API_KEY"),
        ("anthropic/claude-sonnet-4-5", "ANTHROPIC_API_KEY"),
        ("gemini/gemini-2.5-flash", "GEMINI_API_KEY"),
    ],
)
def test_a_missing_key_names_its_variable_before_any_call(model, variable, monkeypatch):
    monkeypatch.delenv(variable, raising=False)
    with pytest.raises(PeriguruError, match=variable):
        LitellmLlm(model=model)


def test_a_named_key_variable_must_be_set(monkeypatch):
    monkeypatch.delenv("MY_PROXY_KEY", raising=False)
    with pytest.raises(PeriguruError, match="MY_PROXY_KEY"):
        get_registry().create(
            "llm",
            {
                "name": "litellm",
                "model": "openai/x",
                "api_base": "http://127.0.0.1:9/v1",
                "api_key_env": "MY_PROXY_KEY",
            },
        )


@pytest.mark.slow
def test_litellm_is_imported_only_when_the_backend_answers():
    code = (
        "import sys\nfrom periguru.plugins import get_registry\n"
        "llm = get_registry().create('llm', {'name': 'litellm', 'model': 'openai/x', "
        "'api_base': 'http://127.0.0.1:9/v1'})\nprint('litellm' in sys.modules)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "False"


@pytest.mark.parametrize("name", CONFIGS)
def test_every_shipped_config_composes_and_builds(name, monkeypatch):
    for variable in ("OPENAI_API_KEY", "ANTHROPIC_API_KEY", "GEMINI_API_KEY"):
        monkeypatch.setenv(variable, "test")
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=[f"+llm={name}"])
    assert cfg.llm.name == "litellm"
    llm = get_registry().create("llm", cfg.llm)
    assert isinstance(llm, LitellmLlm) and llm.model == cfg.llm.model


def test_bad_settings_are_refused_with_the_knob_named():
    with pytest.raises(PeriguruError, match="llm.mode"):
        LitellmLlm(model="openai/x", api_base="http://127.0.0.1:9/v1", mode="json")
