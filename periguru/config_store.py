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

from .agent import AgentSettings
from .plugins import Registration, config_schema, get_registry


def plugin_node(registration: Registration) -> type:
    """The plugin's typed config with its `name` field, the node a group file extends."""
    schema = config_schema(registration.cls)
    fields = [("name", str, dataclasses.field(default=registration.name))]
    return dataclasses.make_dataclass(schema.__name__, fields, bases=(schema,))


@lru_cache(maxsize=1)
def store_schemas() -> None:
    from hydra.core.config_store import ConfigStore

    store = ConfigStore.instance()
    store.store(group="schema", name="agent", node=AgentSettings, provider="periguru")
    for stage, entries in get_registry().entries.items():
        for registration in entries.values():
            store.store(
                group=f"schema/{stage}",
                name=registration.name,
                node=plugin_node(registration),
                provider=registration.package,
            )
