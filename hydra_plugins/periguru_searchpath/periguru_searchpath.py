"""Adds the YAML config folders that installed PeriGuru plugins declare to Hydra's search path."""

from hydra.core.config_search_path import ConfigSearchPath
from hydra.plugins.search_path_plugin import SearchPathPlugin


class PeriguruSearchPathPlugin(SearchPathPlugin):
    def manipulate_search_path(self, search_path: ConfigSearchPath) -> None:
        if not any("periguru.conf" in (e.path or "") for e in search_path.get_path()):
            return
        from periguru.plugins import get_plugin_manager

        for paths in get_plugin_manager().hook.config_search_paths():
            for path in paths or []:
                search_path.append(provider="periguru-plugin", path=path)
