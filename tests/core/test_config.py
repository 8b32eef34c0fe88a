import subprocess
import sys

import pytest
from hydra import compose, initialize_config_module

from periguru.stages import STAGES


@pytest.fixture
def composed():
    with initialize_config_module(config_module="periguru.conf", version_base="1.3"):
        yield lambda *overrides: compose(config_name="periguru", overrides=list(overrides))


def test_the_primary_config_names_every_stage_inline(composed):
    cfg = composed()
    assert all(cfg[stage].name for stage in STAGES)
    assert cfg.formatter.name == "document"


def test_a_group_file_merges_over_the_inline_default(composed):
    cfg = composed("+formatter=grid")
    assert cfg.formatter.name == "grid" and cfg.formatter.columns == 6


def test_the_name_alone_can_be_overridden(composed):
    assert composed("formatter.name=labels").formatter.name == "labels"


def test_two_groups_at_once(composed):
    cfg = composed("+formatter=labels", "formatter.leaves_only=false")
    assert cfg.formatter.name == "labels" and cfg.formatter.leaves_only is False


def test_every_group_file_names_its_plugin():
    from importlib.resources import files

    root = files("periguru.conf")
    for stage in STAGES:
        folder = root / stage
        if not folder.is_dir():
            continue
        for entry in folder.iterdir():
            if entry.name.endswith(".yaml"):
                import yaml

                data = yaml.safe_load(entry.read_text()) or {}
                assert "name" in data, f"{stage}/{entry.name} names no plugin"


def test_an_unknown_group_option_lists_the_available_ones():
    result = subprocess.run([sys.executable, "-m", "periguru.cli", "+formatter=nope"],
                            capture_output=True, text=True)
    assert result.returncode != 0
    assert "Could not find 'formatter/nope'" in result.stderr
    assert "document" in result.stderr and "Traceback" not in result.stderr
