"""`periguru`: run one task end to end (a Hydra app); `periguru plugins` lists what is installed."""
from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Callable

from .errors import PeriguruError
from .plugins import get_registry
from .stages import STAGES

if TYPE_CHECKING:
    from omegaconf import DictConfig


def plugins_command(argv: list[str]) -> int:
    registry = get_registry()
    listing = {stage: [{"name": r.name, "package": r.package}
                       for r in sorted(registry.entries[stage].values(), key=lambda r: r.name)]
               for stage in STAGES}
    if "--json" in argv:
        print(json.dumps(listing, indent=1))
        return 0
    for stage in STAGES:
        print(stage)
        for entry in listing[stage] or [{"name": "(none installed)", "package": ""}]:
            print(f"  {entry['name']:<16} {entry['package']}")
    return 0


def register_search_path() -> None:
    """Hydra finds plugins by scanning `hydra_plugins`, which misses editable installs: say it outright."""
    from hydra.core.plugins import Plugins
    from hydra_plugins.periguru_searchpath.periguru_searchpath import PeriguruSearchPathPlugin

    Plugins.instance().register(PeriguruSearchPathPlugin)


def fail(message: str) -> None:
    print(f"periguru: error: {message}", file=sys.stderr)
    sys.exit(2)


def run(cfg: DictConfig) -> None:
    from hydra.core.hydra_config import HydraConfig

    from .runner import run_task

    try:
        run_task(cfg, Path(HydraConfig.get().runtime.output_dir))
    except PeriguruError as error:
        fail(str(error))


def run_hydra_app(config_name: str, task_function: Callable[[DictConfig], None]) -> None:
    """Start a Hydra app over the packaged conf/, with every plugin's typed schema stored first."""
    import hydra

    from .config_store import store_schemas

    try:
        register_search_path()
        store_schemas()
    except PeriguruError as error:
        fail(str(error))
    hydra.main(config_path="pkg://periguru.conf", config_name=config_name, version_base="1.3")(task_function)()


def main() -> None:
    if sys.argv[1:2] == ["plugins"]:
        sys.exit(plugins_command(sys.argv[2:]))
    if sys.argv[1:2] == ["calibrate"]:  # `periguru calibrate +rig=mujoco`: the rig's own calibrator
        from .rig.calibration import calibrate_command

        del sys.argv[1]
        run_hydra_app("periguru", calibrate_command)
        return
    run_hydra_app("periguru", run)


if __name__ == "__main__":
    main()
