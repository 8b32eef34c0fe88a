"""What PeriGuru puts in Hydra's ConfigStore: the typed `agent` block and one typed node per plugin.

- `schema/agent`: `periguru.agent.AgentSettings`, which conf/periguru.yaml's defaults list names.
- `schema/<stage>/<name>`: the plugin's `name` plus its constructor's parameters with their defaults
  (`periguru.plugins.config_schema`). A group file extends it with `- /schema/<stage>/<name>@_here_`
  and sets only what its preset changes, so the defaults live in the constructor alone, a misspelt
  key fails while Hydra composes, and `--cfg job` shows the values the plugin will get.

Importing `periguru.conf`, as Hydra does to read it, stores them all.
"""

from __future__ import annotations

import dataclasses
from functools import lru_cache
from typing import TYPE_CHECKING

from .agent import AgentSettings
from .guard.settings import GuardSettings
from .plugins import Registration, config_schema, get_registry

if TYPE_CHECKING:
    from hydra.core.config_store import ConfigStore


def plugin_node(registration: Registration) -> type:
    """The plugin's typed config with its `name` field, the node a group file extends."""
    schema = config_schema(registration.cls)
    fields = [("name", str, dataclasses.field(default=registration.name))]
    return dataclasses.make_dataclass(schema.__name__, fields, bases=(schema,))


def store_plugin_node(store: ConfigStore, registration: Registration) -> bool:
    """Store the plugin's node; False, and nothing stored, when its constructor's defaults make no
    typed config (a default that is not a plain value). Such a plugin still fails with a clear
    message when a config picks it (`Registry.create`), and does not stop every other one."""
    from omegaconf.errors import OmegaConfBaseException

    try:
        node = plugin_node(registration)
        store.store(
            group=f"schema/{registration.stage}", name=registration.name, node=node, provider=registration.package
        )
    except OmegaConfBaseException:
        return False
    return True


@lru_cache(maxsize=1)
def store_schemas() -> None:
    from hydra.core.config_store import ConfigStore

    store = ConfigStore.instance()
    store.store(group="schema", name="agent", node=AgentSettings, provider="periguru")
    store.store(group="schema", name="guard", node=GuardSettings, provider="periguru")
    for entries in get_registry().entries.values():
        for registration in entries.values():
            store_plugin_node(store, registration)
