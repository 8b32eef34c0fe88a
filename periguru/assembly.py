"""Builds the agent's stages from a config: one registry lookup per stage."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from omegaconf import DictConfig

from .agent import AgentSettings, Stages
from .errors import PeriguruError
from .perception.pipeline import Perception
from .plugins import get_registry
from .privacy.redacting_llm import with_redaction
from .session import Session
from .stages import PERCEPTION_STAGES, Llm


def stage_maker(cfg: DictConfig, session: Session) -> Callable[[str], Any]:
    """`make(stage)`: the stage's plugin as the config names it, one registry lookup."""
    registry = get_registry()

    def make(stage: str) -> Any:
        if stage not in cfg:
            raise PeriguruError(f"the config names no {stage}: add `{stage}: {{name: ...}}` or +{stage}=NAME")
        return registry.create(stage, cfg[stage], session)

    return make


def build_perception(make: Callable[[str], Any]) -> Perception:
    return Perception(*(make(stage) for stage in PERCEPTION_STAGES))


def build_stages(cfg: DictConfig, session: Session) -> Stages:
    make = stage_maker(cfg, session)
    return Stages(
        camera=make("camera"),
        rectifier=make("rectifier"),
        perception=build_perception(make),
        formatter=make("formatter"),
        retriever=make("retriever"),
        llm=with_redaction(with_reply_cache(make("llm"), cfg), cfg),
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


# The run's own values, checked before anything is built: key -> (what is allowed, check).
MAX_STEPS_LIMIT = 10_000
PHONE_SIDE = (16, 10_000)  # px, as periguru.perception.image_checks accepts


def _whole(value: Any, low: int | None = None, high: int | None = None) -> bool:
    return (
        isinstance(value, int)
        and not isinstance(value, bool)
        and (low is None or value >= low)
        and (high is None or value <= high)
    )


def _text_or_null(value: Any) -> bool:
    return value is None or isinstance(value, str)


RUN_VALUES: dict[str, tuple[str, Any]] = {
    "seed": ("a whole number, e.g. seed=0", _whole),
    "phone.width": (f"a whole number of pixels, {PHONE_SIDE[0]} to {PHONE_SIDE[1]}", lambda v: _whole(v, *PHONE_SIDE)),
    "phone.height": (f"a whole number of pixels, {PHONE_SIDE[0]} to {PHONE_SIDE[1]}", lambda v: _whole(v, *PHONE_SIDE)),
    "phone.seed": ("a whole number, e.g. phone.seed=0", _whole),
    "phone.theme": ("a theme's name, or null", _text_or_null),
    "task.id": ("a task id such as news.open_top_story, or null", _text_or_null),
    "task.instruction": ('a sentence in quotes, task.instruction="...", or null', _text_or_null),
    "agent.max_steps": (f"a whole number from 1 to {MAX_STEPS_LIMIT}", lambda v: _whole(v, 1, MAX_STEPS_LIMIT)),
    "agent.max_failures": ("a whole number of at least 1", lambda v: _whole(v, 1)),
}
for _name, _field in AgentSettings.__dataclass_fields__.items():  # every other agent switch: its type
    if isinstance(_field.default, bool):
        RUN_VALUES.setdefault(f"agent.{_name}", ("true or false", lambda v: isinstance(v, bool)))
    elif isinstance(_field.default, int):
        RUN_VALUES.setdefault(f"agent.{_name}", ("a whole number", _whole))


def check_run_values(cfg: DictConfig) -> None:
    """Every value of RUN_VALUES the config holds is of the allowed kind, else one PeriguruError that
    names each wrong key, its value and what is allowed (before the episode starts)."""
    from omegaconf import OmegaConf

    problems = []
    for key, (allowed, fits) in RUN_VALUES.items():
        value = OmegaConf.select(cfg, key, default=None, throw_on_missing=False)
        if value is None:
            continue  # not set (or null): the default applies
        if not fits(value):
            problems.append(f"{key}={value!r} is not allowed: {key} must be {allowed}")
    if problems:
        raise PeriguruError("; ".join(problems))


def agent_settings(cfg: DictConfig) -> AgentSettings:
    values = dict(cfg.get("agent", {}))
    known = AgentSettings.__dataclass_fields__
    unknown = [k for k in values if k not in known]
    if unknown:
        raise PeriguruError(f"agent has no setting {', '.join(unknown)}; its settings: {', '.join(known)}")
    check_run_values(cfg)
    return AgentSettings(**values)
