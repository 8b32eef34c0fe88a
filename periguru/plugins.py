"""The plugin manager and the registry of stage implementations, by stage and name."""

from __future__ import annotations

import dataclasses
import importlib
import importlib.metadata
import inspect
import os
import sys
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache, lru_cache
from typing import Any, Optional

import pluggy

from . import hookspecs
from .errors import PluginError
from .hookspecs import Register
from .session import Session
from .stages import STAGE_OF, STAGE_TABLE, STAGES

ENTRY_POINT_GROUP = "periguru"
LOAD_PLUGINS_VARIABLE = "PERIGURU_LOAD_PLUGINS"
CORE_PACKAGE = "periguru"

DEFAULT_PLUGINS = (
    "periguru.sim.plugins.screenshot",
    "periguru.cameras.webcam",
    "periguru.cameras.files",
    "periguru.rectifiers.identity",
    "periguru.rectifiers.markers",
    "periguru.rectifiers.contour",
    "periguru.perception.uied",
    "periguru.perception.yolo",
    "periguru.perception.rapidocr_reader",
    "periguru.perception.tesseract_reader",
    "periguru.perception.paddleocr_reader",
    "periguru.perception.icon_labels",
    "periguru.perception.icons",
    "periguru.perception.dbscan_lists",
    "periguru.perception.sorters",
    "periguru.formatters.document",
    "periguru.formatters.labels",
    "periguru.formatters.grid",
    "periguru.retrievers.none",
    "periguru.retrievers.knn",
    "periguru.llms.heuristic",
    "periguru.llms.oracle",
    "periguru.llms.replay",
    "periguru.llms.scripted",
    "periguru.sim.plugins.direct",
    "periguru.guard.confirmers",
)

# Names first-party plugin distributions provide, so that an unknown name can say what to install.
PROVIDED_ELSEWHERE = {
    ("llm", "litellm"): "periguru-litellm (pip install -e plugins/litellm)",
    ("icon_labeller", "vlm"): "periguru-litellm (pip install -e plugins/litellm)",
    ("llm", "local"): "periguru-llamacpp (bash plugins/llamacpp/setup-hook.sh && pip install -e plugins/llamacpp)",
    ("camera", "adb"): "periguru-adb (pip install -e plugins/adb)",
    ("actuator", "adb"): "periguru-adb (pip install -e plugins/adb)",
    ("actuator", "dofbot"): "periguru-dofbot (pip install -e plugins/dofbot)",
    ("camera", "mujoco"): "periguru-mujoco (bash scripts/setup.sh --mujoco, or pip install -e plugins/mujoco)",
    ("actuator", "mujoco"): "periguru-mujoco (bash scripts/setup.sh --mujoco, or pip install -e plugins/mujoco)",
}
# Names the architecture plans (docs/architecture.md) that no distribution provides yet.
PLANNED: set[tuple[str, str]] = set()


@dataclass(frozen=True)
class Registration:
    stage: str
    name: str
    cls: type
    package: str


class Registry:
    """Every registered implementation of every stage, with the package that registered it."""

    def __init__(self, manager: pluggy.PluginManager, packages: dict[object, str]):
        self.entries: dict[str, dict[str, Registration]] = {stage: {} for stage in STAGES}
        for stage in STAGE_TABLE:
            hook = getattr(manager.hook, stage.hook)
            for impl in hook.get_hookimpls():
                package = packages.get(impl.plugin, CORE_PACKAGE)
                impl.function(register=self._registrar(stage.name, package))

    def _registrar(self, stage: str, package: str) -> Register:
        def register(name: str, cls: type) -> None:
            if not isinstance(name, str) or not name:
                raise PluginError(f"{package} registered a {stage} without a name")
            if name in self.entries[stage]:
                other = self.entries[stage][name].package
                raise PluginError(
                    f"two plugins register the {stage} {name!r}: {other} and {package}; "
                    f"uninstall one of them or rename the plugin"
                )
            method = STAGE_OF[stage].method
            if not callable(getattr(cls, method, None)):
                raise PluginError(f"{package} registered {stage} {name!r} as {cls!r}, which has no {method}() method")
            self.entries[stage][name] = Registration(stage, name, cls, package)

        return register

    def names(self, stage: str) -> list[str]:
        return sorted(self.entries[stage])

    def get(self, stage: str, name: str) -> Registration:
        if stage not in self.entries:
            raise PluginError(f"there is no stage {stage!r}; the stages are {', '.join(STAGES)}")
        try:
            return self.entries[stage][name]
        except KeyError:
            pass
        installed = ", ".join(f"{r.name} ({r.package})" for r in self.entries[stage].values()) or "none"
        hint = PROVIDED_ELSEWHERE.get((stage, name))
        advice = f"; {name!r} is provided by {hint}" if hint else ""
        if (stage, name) in PLANNED:
            advice = f"; {name!r} is planned but not built yet"
        raise PluginError(f"unknown {stage} {name!r}. Installed {stage} plugins: {installed}{advice}")

    def create(self, stage: str, config: Mapping[str, Any] | None, session: Session | None = None) -> Any:
        """Build a stage from its config node: `name` picks the plugin, the rest are its parameters.
        The result has the stage's method (checked when it was registered)."""
        registration = self._registration_of(stage, config)
        kwargs = validate_params(registration, _params_of(config))
        if "session" in inspect.signature(registration.cls).parameters:
            kwargs["session"] = session
        try:
            return registration.cls(**kwargs)
        except PluginError:
            raise
        except (ValueError, TypeError, FileNotFoundError, ImportError) as exc:
            raise PluginError(f"{stage} {registration.name!r} ({registration.package}) could not start: {exc}") from exc

    def effective(self, stage: str, config: Mapping[str, Any] | None) -> dict[str, Any]:
        """The config node with every parameter the plugin takes, its constructor's default where the
        node names none: what `create` builds the plugin with."""
        registration = self._registration_of(stage, config)
        return {"name": registration.name, **validate_params(registration, _params_of(config))}

    def _registration_of(self, stage: str, config: Mapping[str, Any] | None) -> Registration:
        if config is None or "name" not in config:
            raise PluginError(f"the {stage} config needs a name, e.g. {stage}.name={self.names(stage)[:1]}")
        return self.get(stage, str(config["name"]))


def _params_of(config: Mapping[str, Any] | None) -> dict[str, Any]:
    from omegaconf import DictConfig, OmegaConf

    values = OmegaConf.to_container(config, resolve=True) if isinstance(config, DictConfig) else dict(config or {})
    assert isinstance(values, dict)
    return {str(k): v for k, v in values.items() if k != "name"}


def _omegaconf_type(annotation: Any) -> Any:
    """The nearest type OmegaConf can check for a constructor annotation (Any where it cannot)."""
    if annotation is inspect.Parameter.empty:
        return Any
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        if len(args) == 1:
            return Optional[_omegaconf_type(args[0])]  # noqa: UP045 (OmegaConf reads typing.Optional)
        return Any
    if origin in (list, tuple):
        items = typing.get_args(annotation)
        return list[_omegaconf_type(items[0])] if items and items[0] is not Ellipsis else list[Any]  # type: ignore[misc]
    if origin is dict:
        return dict[str, Any]
    if annotation in (int, float, str, bool) or origin is typing.Literal:
        return annotation if origin is None else str
    return Any


@cache
def config_schema(cls: type) -> type:
    """A dataclass made from the constructor's keyword parameters: the plugin's typed config."""
    signature = inspect.signature(cls)
    try:
        hints = typing.get_type_hints(cls.__init__)  # type: ignore[misc]
    except Exception:
        hints = {}
    fields: list[tuple[str, Any] | tuple[str, Any, Any]] = []
    for param in signature.parameters.values():
        if param.name == "session" or param.kind in (param.VAR_POSITIONAL, param.VAR_KEYWORD):
            continue
        kind = _omegaconf_type(hints.get(param.name, param.annotation))
        if param.default is inspect.Parameter.empty:
            fields.append((param.name, kind))
        elif isinstance(param.default, (list, dict, tuple)):
            value = param.default
            factory = (lambda v=value: list(v)) if isinstance(value, (list, tuple)) else (lambda v=value: dict(v))
            fields.append((param.name, kind, dataclasses.field(default_factory=factory)))
        else:
            fields.append((param.name, kind, param.default))
    fields.sort(key=lambda f: len(f) > 2)
    return dataclasses.make_dataclass(f"{cls.__name__}Config", fields)


def validate_params(registration: Registration, params: dict[str, Any]) -> dict[str, Any]:
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    schema = config_schema(registration.cls)
    known = [f.name for f in dataclasses.fields(schema)]
    where = f"{registration.stage} {registration.name!r} ({registration.package})"
    unknown = [k for k in params if k not in known]
    if unknown:
        listing = ", ".join(known) or "none"
        raise PluginError(f"{where} has no parameter {', '.join(map(repr, unknown))}; its parameters: {listing}")
    try:
        merged = OmegaConf.merge(OmegaConf.structured(schema), params)
        values = OmegaConf.to_container(merged, resolve=True, throw_on_missing=True)
    except OmegaConfBaseException as exc:
        message = str(exc).splitlines()[0]
        key = getattr(exc, "full_key", "") or "?"
        raise PluginError(f"{where}: bad value for parameter {key!r}: {message}") from None
    assert isinstance(values, dict)
    return {str(k): v for k, v in values.items()}


def _wanted_packages() -> set[str] | None:
    value = os.environ.get(LOAD_PLUGINS_VARIABLE)
    if value is None:
        return None
    return {name.strip().lower().replace("_", "-") for name in value.split(",") if name.strip()}


@lru_cache(maxsize=1)
def _manager_and_packages() -> tuple[pluggy.PluginManager, dict[object, str]]:
    manager = pluggy.PluginManager("periguru")
    manager.add_hookspecs(hookspecs)
    packages: dict[object, str] = {}
    for module_name in DEFAULT_PLUGINS:
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            if exc.name and module_name.startswith(exc.name):
                continue
            raise
        manager.register(module, name=module_name)
        packages[module] = CORE_PACKAGE
    wanted = _wanted_packages()
    for entry_point in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        package = entry_point.dist.name if entry_point.dist else entry_point.module
        if wanted is not None and package.lower().replace("_", "-") not in wanted:
            continue
        if manager.get_plugin(entry_point.name) is not None:
            continue
        try:
            plugin = entry_point.load()
        except Exception as exc:  # a broken third-party package must not take the tool down
            print(f"periguru: skipped plugin {entry_point.name!r} from {package}: {exc}", file=sys.stderr)
            continue
        manager.register(plugin, name=entry_point.name)
        packages[plugin] = package
    return manager, packages


def get_plugin_manager() -> pluggy.PluginManager:
    return _manager_and_packages()[0]


@lru_cache(maxsize=1)
def get_registry() -> Registry:
    return Registry(*_manager_and_packages())


def reset_plugins() -> None:
    """Forget loaded plugins (after installing one in the same process, or in tests)."""
    _manager_and_packages.cache_clear()
    get_registry.cache_clear()
