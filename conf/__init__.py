"""PeriGuru's packaged Hydra configs (`pkg://periguru.conf`).

Importing this package, as Hydra does to read it, stores the typed `agent` block
(`periguru.agent.AgentSettings`, the one place its defaults live) that periguru.yaml's defaults list
names: every way of composing these configs (the CLI, tests, benchmarks) gets the same settings.
"""
from hydra.core.config_store import ConfigStore

from periguru.agent import AgentSettings

ConfigStore.instance().store(group="schema", name="agent", node=AgentSettings, provider="periguru")
