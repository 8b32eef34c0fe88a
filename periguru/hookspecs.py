"""The hooks a plugin implements: one collecting hook per stage, plus `config_search_paths`.

The collecting hooks are made from `periguru.stages.STAGE_TABLE`, one per row, named
`register_<stage>s` (`register_cameras` … `register_actuators`). Each receives `register(name, cls)`:

    from periguru import hookimpl

    @hookimpl
    def register_detectors(register):
        register("mydetector", MyDetector)

docs/architecture.md shows a working example of every hook.
"""

from __future__ import annotations

from collections.abc import Callable

import pluggy

from .stages import STAGE_TABLE, StageSpec

hookspec = pluggy.HookspecMarker("periguru")
hookimpl = pluggy.HookimplMarker("periguru")

Register = Callable[[str, type], None]
"""What a collecting hook receives: `register(name, cls)` adds `cls` under `name` to its stage."""


def _collecting_hookspec(stage: StageSpec) -> Callable[[Register], None]:
    def hook(register: Register) -> None:
        """Replaced below by the stage's own text."""

    hook.__name__ = hook.__qualname__ = stage.hook
    hook.__doc__ = stage.hook_doc
    return hookspec(hook)


for _stage in STAGE_TABLE:
    globals()[_stage.hook] = _collecting_hookspec(_stage)
del _stage


@hookspec
def config_search_paths() -> list[str]:  # type: ignore[empty-body]
    """Return Hydra config search paths (e.g. `pkg://my_plugin.conf`) holding your YAML groups."""
