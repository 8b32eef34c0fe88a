"""One task, start to end: the phone (when simulated), the stages, the agent, the verdict."""

from __future__ import annotations

import sys
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from .actions import format_action
from .agent import Agent
from .assembly import agent_settings, build_stages, check_run_values
from .episode import Episode, Step
from .errors import PeriguruError
from .guard.build import build_guard
from .interrupts import deferred
from .logging_policy import quiet_third_party_loggers
from .privacy.secrets import install_log_scrubber, scrub_folder
from .recorder import EpisodeRecorder
from .session import Session


def open_task(cfg: DictConfig):
    """The task and a fresh simulated phone for it, or (None, None) for a free instruction."""
    task_cfg = cfg.get("task", {})
    if not task_cfg.get("id"):
        return None, None
    from .sim.tasks import get_task

    phone_cfg = cfg.get("phone", {})
    task = get_task(str(task_cfg.id))
    phone = task.new_phone(
        theme=phone_cfg.get("theme"),
        size=(int(phone_cfg.get("width", 1080)), int(phone_cfg.get("height", 2340))),
        seed=int(phone_cfg.get("seed", 0)),
    )
    return task, phone


def print_step(step: Step) -> None:
    call = format_action(step.action) if step.action is not None else "(unreadable reply)"
    mark = "ok " if step.outcome.ok else "ERR"
    took = ", ".join(f"{k} {v:.0f} ms" for k, v in step.timings.items() if "." not in k)
    print(f"  step {step.index + 1:>2} {mark} {call:<28} {step.outcome.feedback[:70]}  [{took}]", flush=True)


def write_video(run_dir: Path, quiet: bool) -> None:
    """episode.mp4 (agent.video=true): a video that cannot be made is said, never a failed task."""
    from .video import write_episode_video

    try:
        path = write_episode_video(run_dir)
    except PeriguruError as error:
        print(f"periguru: no video: {error}", file=sys.stderr, flush=True)
        return
    if not quiet:
        print(f"Video: {path}", flush=True)


def run_task(cfg: DictConfig, run_dir: Path, quiet: bool = False) -> Episode:
    quiet_third_party_loggers()
    install_log_scrubber()  # no API key in any log line from here on
    scrub_folder(run_dir / ".hydra")  # nor in Hydra's copy of the config
    check_run_values(cfg)  # a wrong value is said before anything is built or written
    task, phone = open_task(cfg)
    instruction = cfg.get("task", {}).get("instruction") or (task.instruction if task else None)
    if not instruction:
        raise PeriguruError('no task: pick one with task.id=ID or give task.instruction="..."')
    session = Session(
        run_dir=run_dir,
        phone=phone,
        task=task,
        seed=int(cfg.get("seed", 0)),
        rig=OmegaConf.to_container(cfg.rig, resolve=True) if cfg.get("rig") else {},
    )
    stages = build_stages(cfg, session)
    agent = Agent(
        stages,
        agent_settings(cfg),
        EpisodeRecorder(run_dir),
        on_step=None if quiet else print_step,
        guard=build_guard(cfg, session, stages.actuator),
    )
    if not quiet:
        print(f"Task: {instruction}" + (f"  [{task.id}, app {task.app}]" if task else ""), flush=True)
    episode = agent.run(
        instruction,
        task_id=task.id if task else "",
        app=task.app if task else "",
        config=OmegaConf.to_container(cfg, resolve=True),
    )
    if task is not None and getattr(stages.actuator, "simulated", False):  # a real phone's state is not the sim's
        episode.success = bool(task.is_solved(phone))
        with deferred():  # the verdict is written whole, or not at all
            agent.recorder.save(episode)
    if getattr(agent.settings, "video", False):
        write_video(run_dir, quiet)
    if not quiet:
        verdict = {True: "SUCCESS", False: "FAILURE", None: "(no success check)"}[episode.success]
        print(
            f"{verdict}: the episode ended ({episode.result}) after {len(episode.steps)} steps: {episode.reason}. "
            f"Episode written to {run_dir}",
            flush=True,
        )
    return episode
