"""Every hook has a test and a documented example (in datasette's style), and the one list of
stages cannot drift: the hooks, the protocols, the registry and docs/architecture.md all follow
periguru.stages.STAGE_TABLE."""

import re
import types
import typing
from pathlib import Path

import numpy as np
import pluggy
import pytest

from periguru import hookspecs
from periguru.actions import Back
from periguru.elements import Element
from periguru.geometry import Box
from periguru.guard.request import ConfirmRequest
from periguru.plugins import Registry, get_plugin_manager, get_registry
from periguru.screen import Frame, Screen
from periguru.stages import PROTOCOLS, STAGE_TABLE, STAGES, Prompt

DOC = Path(__file__).resolve().parents[2] / "docs" / "architecture.md"


def hook_names() -> list[str]:
    """The hooks pluggy sees in periguru.hookspecs."""
    manager = pluggy.PluginManager("periguru")
    manager.add_hookspecs(hookspecs)
    return sorted(name for name in vars(manager.hook) if not name.startswith("_"))


def documented_examples() -> dict[str, str]:
    """The first python block under each `### \\`hook\\`` heading of the architecture page."""
    text = DOC.read_text()
    found = {}
    for match in re.finditer(r"^### `(\w+)`\n(.*?)(?=^### |^## |\Z)", text, re.S | re.M):
        block = re.search(r"```python\n(.*?)```", match.group(2), re.S)
        if block:
            found[match.group(1)] = block.group(1)
    return found


def as_plugin(hook: str) -> types.ModuleType:
    module = types.ModuleType(f"documented_{hook}")
    exec(compile(documented_examples()[hook], f"docs/architecture.md ({hook})", "exec"), vars(module))
    return module


def registry_of(plugin: object) -> Registry:
    manager = pluggy.PluginManager("periguru")
    manager.add_hookspecs(hookspecs)
    manager.register(plugin)
    return Registry(manager, {plugin: "docs"})


def sample_inputs(stage: str) -> tuple:
    """A small real input for each stage's method."""
    image = np.full((240, 120, 3), 200, np.uint8)
    icon = Element(id=0, cls="Icon", box=Box(10, 10, 40, 40))
    text = Element(id=1, cls="Text", box=Box(10, 60, 100, 80), text="Settings")
    screen = Screen(image=image, width=120, height=240, elements=[icon, text], order=[0, 1])
    prompt = Prompt(system="", text="Task: open the settings", task="open the settings", screen=screen)
    return {
        "camera": (),
        "rectifier": (Frame(image),),
        "detector": (image,),
        "ocr": (image,),
        "icon_labeller": (image, [icon, text]),
        "clusterer": ([icon, text], (120, 240)),
        "sorter": ([text, icon], (120, 240)),
        "formatter": (screen, []),
        "retriever": ("open the settings", "settings"),
        "llm": (prompt,),
        "actuator": (Back(), screen),
        "confirmer": (ConfirmRequest("Tap(1)", "it touches 'Send'", "send the photo", "Send"),),
    }[stage]


def returned_type(spec) -> type:
    hint = typing.get_type_hints(getattr(spec.protocol, spec.method))["return"]
    return typing.get_origin(hint) or hint


def test_the_hooks_are_the_stages_collecting_hooks_and_config_search_paths():
    assert hook_names() == sorted([stage.hook for stage in STAGE_TABLE] + ["config_search_paths"])


def test_every_collecting_hook_takes_register_and_says_what_to_register():
    for stage in STAGE_TABLE:
        hook = getattr(hookspecs, stage.hook)
        assert getattr(hook, "periguru_spec", None) is not None, f"{stage.hook} is not a hookspec"
        assert list(typing.get_type_hints(hook)) == ["register", "return"]
        assert stage.call in hook.__doc__


def test_the_derived_lists_follow_the_table():
    assert tuple(stage.name for stage in STAGE_TABLE) == STAGES
    assert list(PROTOCOLS) == list(STAGES) and set(get_registry().entries) == set(STAGES)
    for stage in STAGE_TABLE:
        assert callable(getattr(stage.protocol, stage.method)), f"{stage.protocol.__name__} has no {stage.method}"
        assert stage.part in ("observe", "perceive", "decide", "act")


def test_every_stage_has_a_built_in_plugin_and_its_config_folder():
    from importlib.resources import files

    for stage in STAGES:
        assert get_registry().names(stage), f"no plugin for {stage}"
        assert (files("periguru.conf") / stage).is_dir(), f"conf/{stage}/ is missing"


def test_every_hook_has_a_documented_example():
    missing = set(hook_names()) - set(documented_examples())
    assert not missing, f"docs/architecture.md has no example for {sorted(missing)}"


def test_the_stage_table_on_the_page_shows_every_stage_as_the_code_has_it():
    text = DOC.read_text()
    for stage in STAGE_TABLE:
        row = f"| {stage.name} | {stage.part} | `{stage.call}` | `{stage.hook}` |"
        assert row in text, f"docs/architecture.md: the stage table needs the row {row} ..."


@pytest.mark.parametrize("stage", STAGE_TABLE, ids=lambda s: s.hook)
def test_hook_register_stage_from_the_documented_example(stage):
    """The page's example registers a plugin that is built from its name and does its job."""
    registry = registry_of(as_plugin(stage.hook))
    assert len(registry.names(stage.name)) == 1, "the example should register exactly one plugin"
    name = registry.names(stage.name)[0]
    plugin = registry.create(stage.name, {"name": name})
    result = getattr(plugin, stage.method)(*sample_inputs(stage.name))
    assert isinstance(result, returned_type(stage)), f"{stage.method}() returned {type(result).__name__}"
    other_stages = [s for s in STAGES if s != stage.name]
    assert not any(registry.names(s) for s in other_stages)


def test_hook_config_search_paths_from_the_documented_example():
    manager = pluggy.PluginManager("periguru")
    manager.add_hookspecs(hookspecs)
    manager.register(as_plugin("config_search_paths"))
    assert manager.hook.config_search_paths() == [["pkg://my_plugin.conf"]]


def test_hook_config_search_paths_of_the_installed_plugins_are_real_packages():
    from importlib.resources import files

    for paths in get_plugin_manager().hook.config_search_paths():
        for path in paths:
            assert path.startswith("pkg://") and files(path.removeprefix("pkg://")).is_dir(), path
