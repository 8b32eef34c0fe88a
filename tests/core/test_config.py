import subprocess
import sys

import pytest
import yaml
from hydra import compose, initialize_config_module

from periguru.plugins import get_plugin_manager, get_registry
from periguru.stages import STAGES


@pytest.fixture
def composed():
    with initialize_config_module(config_module="periguru.conf", version_base="1.3"):
        yield lambda *overrides: compose(config_name="periguru", overrides=list(overrides))


def test_the_primary_config_names_every_stage_inline(composed):
    cfg = composed()
    assert all(cfg[stage].name for stage in STAGES)
    assert cfg.formatter.name == "document"


def test_a_group_file_merges_over_the_inline_default_with_the_constructor_defaults(composed):
    cfg = composed("+formatter=grid")
    assert cfg.formatter.name == "grid" and cfg.formatter.columns == 6  # GridFormatter(columns=6)
    assert composed("+formatter=grid", "formatter.columns=4").formatter.columns == 4


def test_a_misspelt_key_of_a_group_file_fails_while_composing(composed):
    with pytest.raises(Exception, match="colums"):
        composed("+formatter=grid", "formatter.colums=4")


def test_the_effective_config_fills_in_the_constructor_defaults():
    assert get_registry().effective("formatter", {"name": "grid"}) == {"name": "grid", "columns": 6}


def test_the_name_alone_can_be_overridden(composed):
    assert composed("formatter.name=labels").formatter.name == "labels"


def test_two_groups_at_once(composed):
    cfg = composed("+formatter=labels", "formatter.leaves_only=false")
    assert cfg.formatter.name == "labels" and cfg.formatter.leaves_only is False


def group_files():
    """Every stage group file of the core and of the installed plugin packages."""
    from importlib.resources import files

    roots = [files("periguru.conf")]
    for paths in get_plugin_manager().hook.config_search_paths():
        roots += [files(path.removeprefix("pkg://")) for path in paths or [] if path.startswith("pkg://")]
    return [
        (stage, entry)
        for root in roots
        for stage in STAGES
        if (root / stage).is_dir()
        for entry in (root / stage).iterdir()
        if entry.name.endswith(".yaml")
    ]


@pytest.mark.slow
def test_every_group_file_names_its_plugin(composed):
    for stage, entry in group_files():
        option = entry.name.removesuffix(".yaml")
        assert composed(f"+{stage}={option}")[stage].name in get_registry().names(stage), f"{stage}/{entry.name}"


@pytest.mark.slow
def test_group_files_hold_presets_not_copies_of_the_constructor_defaults(composed):
    """A plugin's defaults live in its constructor; a group file only says what it changes (a preset
    named after a value, such as llm/gpt-4o.yaml's model, pins it even while it is the default)."""
    registry = get_registry()
    for stage, entry in group_files():
        data = yaml.safe_load(entry.read_text()) or {}
        option = entry.name.removesuffix(".yaml")
        defaults = registry.effective(stage, {"name": composed(f"+{stage}={option}")[stage].name})
        copies = [
            key
            for key, value in data.items()
            if key not in ("name", "defaults") and defaults.get(key) == value and value != option
        ]
        assert not copies, f"{stage}/{entry.name} repeats its constructor's defaults for {copies}"


def test_the_agent_block_comes_from_the_agent_settings(composed):
    from dataclasses import asdict

    from periguru.agent import AgentSettings

    assert dict(composed().agent) == asdict(AgentSettings())
    assert composed("agent.max_steps=3").agent.max_steps == 3
    with pytest.raises(Exception, match="max_step"):
        composed("agent.max_step=3")


@pytest.mark.slow
def test_an_unknown_group_option_lists_the_available_ones():
    result = subprocess.run([sys.executable, "-m", "periguru.cli", "+formatter=nope"], capture_output=True, text=True)
    assert result.returncode != 0
    assert "Could not find 'formatter/nope'" in result.stderr
    assert "document" in result.stderr and "Traceback" not in result.stderr


def test_a_plugin_whose_defaults_make_no_typed_config_is_left_out_of_the_store_only():
    from hydra.core.config_store import ConfigStore

    from periguru.config_store import store_plugin_node
    from periguru.plugins import Registration

    class OddDetector:
        def __init__(self, thing: object = object()):
            self.thing = thing

        def detect(self, image):
            return []

    class PlainDetector:
        def __init__(self, threshold: float = 0.5):
            self.threshold = threshold

        def detect(self, image):
            return []

    store = ConfigStore.instance()
    assert not store_plugin_node(store, Registration("detector", "odd-test", OddDetector, "pkg"))
    assert store_plugin_node(store, Registration("detector", "plain-test", PlainDetector, "pkg"))
    assert "plain-test.yaml" in store.list("schema/detector") and "odd-test.yaml" not in store.list("schema/detector")
