"""Builds the agent's stages from a config: one registry lookup per stage."""

from __future__ import annotations

from typing import Any

from omegaconf import DictConfig

from .agent import AgentSettings, Stages
from .errors import PeriguruError
from .perception.pipeline import Perception
from .plugins import get_registry
from .session import Session
from .stages import PERCEPTION_STAGES, Llm


def build_stages(cfg: DictConfig, session: Session) -> Stages:
    registry = get_registry()

    def make(stage: str) -> Any:
        if stage not in cfg:
            raise PeriguruError(f"the config names no {stage}: add `{stage}: {{name: ...}}` or +{stage}=NAME")
        return registry.create(stage, cfg[stage], session)

    perception = Perception(*(make(stage) for stage in PERCEPTION_STAGES))
    return Stages(
        camera=make("camera"),
        rectifier=make("rectifier"),
        perception=perception,
        formatter=make("formatter"),
        retriever=make("retriever"),
        llm=with_reply_cache(make("llm"), cfg),
        actuator=make("actuator"),
    )


def with_reply_cache(llm: Llm, cfg: DictConfig) -> Llm:
    """The backend, wrapped so that every reply is stored for `replay` (unless the config says not).
    Replies are filed under the backend's name and its model, the constructor's default model when
    the config names none."""
    from .llms.reply_cache import cache_identity, cached

    settings = cfg.get("llm_cache") or {}
    if not settings.get("enabled", False) or str(cfg.llm.name) in set(settings.get("skip", [])):
        return llm
    wrapped: Llm = cached(llm, settings.get("dir") or None, *cache_identity(get_registry().effective("llm", cfg.llm)))
    return wrapped


def agent_settings(cfg: DictConfig) -> AgentSettings:
    values = dict(cfg.get("agent", {}))
    known = AgentSettings.__dataclass_fields__
    unknown = [k for k in values if k not in known]
    if unknown:
        raise PeriguruError(f"agent has no setting {', '.join(unknown)}; its settings: {', '.join(known)}")
    return AgentSettings(**values)
