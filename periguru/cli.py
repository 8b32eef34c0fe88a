"""`periguru`: run one task end to end (a Hydra app); `periguru plugins` lists what is installed.

Exit status: 0 the task succeeded (or, with no success check, the assistant called Finish());
1 the task failed (FAILURE, a step limit, too many failed steps); 2 a usage or config error, found
before the episode starts (one line, no traceback); 3 a runtime error: a stage failed during the
episode, or a bug (its traceback is shown, episode.json says "error"); 130 Ctrl-C, 143 SIGTERM
(one line; the files written so far are whole and agree).
"""

from __future__ import annotations

import functools
import json
import os
import sys
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from .errors import PeriguruError
from .interrupts import exit_code_of, install
from .plugins import get_registry
from .stages import STAGES

if TYPE_CHECKING:
    from omegaconf import DictConfig

    from .episode import Episode


def plugins_command(argv: list[str]) -> int:
    registry = get_registry()
    listing = {
        stage: [
            {"name": r.name, "package": r.package}
            for r in sorted(registry.entries[stage].values(), key=lambda r: r.name)
        ]
        for stage in STAGES
    }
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


EXIT_SUCCESS, EXIT_TASK_FAILED, EXIT_USAGE, EXIT_RUNTIME = 0, 1, 2, 3


class _Run:
    """What the task function tells main(): did it start, where it writes, the worst exit status."""

    started = False
    run_dir: Path | None = None
    status = EXIT_SUCCESS


def _report(status: int) -> None:
    _Run.status = max(_Run.status, status)


def fail(message: str, status: int = EXIT_USAGE) -> None:
    print(f"periguru: error: {message}", file=sys.stderr, flush=True)
    sys.exit(status)


def episode_status(episode: Episode) -> int:
    """The exit status an episode earns (see the module's docstring)."""
    if episode.success is True:
        return EXIT_SUCCESS
    if episode.result == "error":
        return EXIT_RUNTIME
    if episode.success is None and episode.result == "finished":
        return EXIT_SUCCESS
    return EXIT_TASK_FAILED


def run(cfg: DictConfig) -> None:
    from hydra.core.hydra_config import HydraConfig

    from .runner import run_task

    _Run.started = True
    _Run.run_dir = Path(HydraConfig.get().runtime.output_dir)
    try:
        episode = run_task(cfg, _Run.run_dir)
    except PeriguruError as error:
        print(f"periguru: error: {error}", file=sys.stderr, flush=True)
        _report(EXIT_USAGE)
        return
    except Exception as error:  # a bug: show where, say what the record holds, exit 3
        traceback.print_exc()
        print(
            f"periguru: internal error: {type(error).__name__}: {error} (the run so far is in {_Run.run_dir})",
            file=sys.stderr,
            flush=True,
        )
        _report(EXIT_RUNTIME)
        return
    _report(episode_status(episode))


def config_error_message(error: BaseException) -> str:
    """One readable message for an error Hydra met while composing the config."""
    import yaml

    cause: BaseException | None = error
    while cause is not None:
        if isinstance(cause, yaml.MarkedYAMLError):
            mark = cause.problem_mark or cause.context_mark
            where = f"{mark.name}:{mark.line + 1}: " if mark else ""
            return f"{where}the YAML does not parse: {cause.problem or cause}"
        cause = cause.__cause__ or cause.__context__
    lines = [str(error).strip()]
    if error.__cause__ is not None and str(error.__cause__).strip() not in lines[0]:
        lines.append(str(error.__cause__).strip())
    return "\n".join(line for line in lines if line) or type(error).__name__


def run_hydra_app(config_name: str, task_function: Callable[[DictConfig], None]) -> None:
    """Start a Hydra app over the packaged conf/, with every plugin's typed schema stored first."""
    import hydra

    from .config_store import store_schemas

    try:
        register_search_path()
        store_schemas()
    except PeriguruError as error:
        fail(str(error))

    @functools.wraps(task_function)
    def started(cfg: DictConfig) -> None:
        _Run.started = True  # from here on an error is the run's, not the config's
        task_function(cfg)

    full_errors = bool(os.environ.get("HYDRA_FULL_ERROR"))
    os.environ["HYDRA_FULL_ERROR"] = "1"  # Hydra raises, and the error is said here in one message
    try:
        hydra.main(config_path="pkg://periguru.conf", config_name=config_name, version_base="1.3")(started)()
    except Exception as error:
        if full_errors:
            raise
        if not _Run.started:
            fail(f"the config is not valid: {config_error_message(error)}", EXIT_USAGE)
        if not isinstance(error, PeriguruError):  # a bug in a task function: show where
            traceback.print_exc()
        fail(f"{type(error).__name__}: {error}" if not isinstance(error, PeriguruError) else str(error), EXIT_RUNTIME)
    finally:
        if not full_errors:
            os.environ.pop("HYDRA_FULL_ERROR", None)


def main() -> None:
    install()
    try:
        _main()
    except KeyboardInterrupt as interrupt:
        where = f"; the episode so far is in {_Run.run_dir}" if _Run.run_dir else ""
        print(f"\nperiguru: {interrupt or 'stopped by SIGINT'}{where}", file=sys.stderr, flush=True)
        sys.exit(exit_code_of(interrupt))
    sys.exit(_Run.status)


def _main() -> None:
    if sys.argv[1:2] == ["plugins"]:
        sys.exit(plugins_command(sys.argv[2:]))
    if sys.argv[1:2] == ["perceive"]:  # `periguru perceive IMAGE...`: perception alone, on your pictures
        from .perceive import perceive_command

        sys.exit(perceive_command(sys.argv[2:]))
    if sys.argv[1:2] == ["calibrate"]:  # `periguru calibrate +rig=mujoco`: the rig's own calibrator
        from .rig.calibration import calibrate_command

        del sys.argv[1]
        run_hydra_app("periguru", calibrate_command)
        return
    run_hydra_app("periguru", run)


if __name__ == "__main__":
    main()
