"""Plan SR and Execution SR from one `periguru-bench` run: which routes a task runs through.

- `execution`: the configured stages as they are. When they form a rig (a `rig` in the config, or a
  camera or actuator other than the software pair `screenshot` / `direct`), this is the paper's
  Execution SR: the episode sees the phone through the camera and touches it with the arm.
- `plan`: the same decision stages (perception, formatter, retriever, LLM, agent settings) with the
  camera, rectifier and actuator swapped for `bench.plan_stages` (by default `screenshot`,
  `identity`, `direct` with snap-to-interactive): the planned actions executed in software on the
  nearest interactive element, the paper's Plan SR. Without a rig the configured stages already are
  that, and run unchanged.

`bench.routes: auto` runs [execution, plan] for a rig and [plan] otherwise; a list picks them outright
(e.g. [execution, plan] without a rig, for tests; [execution] for the rig alone). Each task runs once
per route, in its own episode folder; results.jsonl holds one line per (task, route).
"""

from __future__ import annotations

from omegaconf import DictConfig, OmegaConf

from ..errors import PeriguruError

ROUTES = ("execution", "plan")
SOFTWARE = {"camera": "screenshot", "actuator": "direct"}
SWAPPED_STAGES = ("camera", "rectifier", "actuator")
DEFAULT_PLAN_STAGES = {
    "camera": {"name": "screenshot"},
    "rectifier": {"name": "identity"},
    "actuator": {"name": "direct", "snap_to_interactive": True},
}


def uses_rig(cfg: DictConfig) -> bool:
    """A rig in the config, or a camera or actuator that is not the software pair."""
    if cfg.get("rig"):
        return True
    return any(str(cfg.get(stage, {}).get("name", name)) != name for stage, name in SOFTWARE.items())


def routes_of(cfg: DictConfig) -> list[str]:
    chosen = cfg.get("bench", {}).get("routes", "auto")
    if chosen in (None, "auto"):
        return ["execution", "plan"] if uses_rig(cfg) else ["plan"]
    if isinstance(chosen, str):
        chosen = [chosen]
    chosen = [str(route) for route in chosen]
    unknown = [route for route in chosen if route not in ROUTES]
    if unknown or not chosen or len(set(chosen)) != len(chosen):
        raise PeriguruError(f"bench.routes must be auto or a list of distinct routes from {list(ROUTES)}, not {chosen}")
    return chosen


def route_config(cfg: DictConfig, route: str) -> DictConfig:
    """The config a route runs: the rig's stages swapped for the software ones on the plan route."""
    if route == "execution" or not uses_rig(cfg):
        return cfg
    swapped = OmegaConf.to_container(cfg, resolve=False)
    plan_stages = cfg.get("bench", {}).get("plan_stages") or DEFAULT_PLAN_STAGES
    for stage in SWAPPED_STAGES:
        if stage in plan_stages:
            swapped[stage] = (
                OmegaConf.to_container(plan_stages[stage])
                if OmegaConf.is_config(plan_stages[stage])
                else dict(plan_stages[stage])
            )
    swapped["rig"] = None  # the software route builds no rig (no scene, no calibration)
    return OmegaConf.create(swapped)


def episodes_folder(routes: list[str], route: str) -> str:
    """The first route's episodes under episodes/ (as for a plain run), any other under ROUTE_episodes/."""
    return "episodes" if route == routes[0] else f"{route}_episodes"
