import json
import subprocess
import sys

import pluggy
import pytest

from periguru import hookimpl, hookspecs
from periguru.errors import PluginError
from periguru.plugins import DEFAULT_PLUGINS, Registry, config_schema, get_registry


class CountingDetector:
    def __init__(self, threshold: float = 0.5, classes: list = ("Icon",), name_hint: str | None = None):
        self.threshold, self.classes = threshold, list(classes)

    def detect(self, image):
        return []


class NoMethod:
    pass


class DetectorPlugin:
    @hookimpl
    def register_detectors(self, register):
        register("counting", CountingDetector)


class ClashingPlugin:
    @hookimpl
    def register_detectors(self, register):
        register("counting", CountingDetector)


class BrokenPlugin:
    @hookimpl
    def register_detectors(self, register):
        register("broken", NoMethod)


def registry_of(*plugins):
    manager = pluggy.PluginManager("periguru")
    manager.add_hookspecs(hookspecs)
    packages = {}
    for i, plugin in enumerate(plugins):
        manager.register(plugin, name=f"p{i}")
        packages[plugin] = f"package-{i}"
    return Registry(manager, packages)


def test_a_plugin_registers_by_name_and_is_built_with_its_params():
    registry = registry_of(DetectorPlugin())
    assert registry.names("detector") == ["counting"]
    detector = registry.create("detector", {"name": "counting", "threshold": 0.25})
    assert isinstance(detector, CountingDetector) and detector.threshold == 0.25
    assert registry.get("detector", "counting").package == "package-0"


def test_duplicate_names_are_an_error_naming_both_packages():
    with pytest.raises(PluginError, match="package-0 and package-1"):
        registry_of(DetectorPlugin(), ClashingPlugin())


def test_a_class_without_the_stage_method_is_refused():
    with pytest.raises(PluginError, match="no detect"):
        registry_of(BrokenPlugin())


def test_unknown_name_lists_installed_ones_and_the_package_that_provides_it():
    registry = registry_of(DetectorPlugin())
    with pytest.raises(PluginError) as error:
        registry.get("llm", "litellm")
    assert "none" in str(error.value) and "periguru-litellm" in str(error.value)
    with pytest.raises(PluginError) as error:
        registry.get("detector", "nope")
    assert "counting (package-0)" in str(error.value)


def test_misspelt_parameter_names_the_key_the_plugin_and_the_real_ones():
    registry = registry_of(DetectorPlugin())
    with pytest.raises(PluginError) as error:
        registry.create("detector", {"name": "counting", "treshold": 0.3})
    message = str(error.value)
    assert "'treshold'" in message and "counting" in message and "threshold" in message


def test_a_parameter_of_the_wrong_type_is_refused():
    registry = registry_of(DetectorPlugin())
    with pytest.raises(PluginError, match="threshold"):
        registry.create("detector", {"name": "counting", "threshold": "high"})


def test_the_typed_schema_comes_from_the_constructor():
    from dataclasses import fields

    schema = config_schema(CountingDetector)
    assert [f.name for f in fields(schema)] == ["threshold", "classes", "name_hint"]
    assert schema().threshold == 0.5 and schema().classes == ["Icon"]


def test_every_default_plugin_module_imports():
    import importlib

    for module in DEFAULT_PLUGINS:
        importlib.import_module(module)


@pytest.mark.slow
def test_the_plugins_command_lists_every_stage_as_json():
    out = subprocess.run(
        [sys.executable, "-m", "periguru.cli", "plugins", "--json"], check=True, capture_output=True, text=True
    ).stdout
    listing = json.loads(out)
    assert set(listing) == set(get_registry().entries)
    assert {"name": "document", "package": "periguru"} in listing["formatter"]


def test_the_load_variable_keeps_third_party_packages_out(monkeypatch):
    from periguru import plugins

    monkeypatch.setenv(plugins.LOAD_PLUGINS_VARIABLE, "")
    plugins.reset_plugins()
    try:
        packages = {r.package for stage in plugins.get_registry().entries.values() for r in stage.values()}
        assert packages <= {"periguru"}
    finally:
        monkeypatch.delenv(plugins.LOAD_PLUGINS_VARIABLE)
        plugins.reset_plugins()
