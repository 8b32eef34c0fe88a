"""Builds the agent's stages from a config: one registry lookup per stage."""
from __future__ import annotations

from omegaconf import DictConfig

from .agent import AgentSettings, Stages
from .errors import PeriguruError
from .perception.pipeline import Perception
from .plugins import get_registry
from .session import Session

PERCEPTION_STAGES = ("detector", "ocr", "icon_labeller", "clusterer", "sorter")


def build_stages(cfg: DictConfig, session: Session) -> Stages:
    registry = get_registry()

    def make(stage: str):
        if stage not in cfg:
            raise PeriguruError(f"the config names no {stage}: add `{stage}: {{name: ...}}` or +{stage}=NAME")
        return registry.create(stage, cfg[stage], session)

    perception = Perception(*(make(stage) for stage in PERCEPTION_STAGES))
    return Stages(camera=make("camera"), rectifier=make("rectifier"), perception=perception,
                  formatter=make("formatter"), retriever=make("retriever"), llm=make("llm"),
                  actuator=make("actuator"))


def agent_settings(cfg: DictConfig) -> AgentSettings:
    values = dict(cfg.get("agent", {}))
    known = AgentSettings.__dataclass_fields__
    unknown = [k for k in values if k not in known]
    if unknown:
        raise PeriguruError(f"agent has no setting {', '.join(unknown)}; its settings: {', '.join(known)}")
    return AgentSettings(**values)
