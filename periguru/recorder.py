"""Writes an episode to disk as it happens: one JSON line and one annotated picture per step."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
from PIL import Image

from .actions import format_action
from .annotate import draw_elements, draw_touch
from .episode import Episode, Step
from .screen import Screen

STEPS_FILE = "steps.jsonl"
EPISODE_FILE = "episode.json"


def _write_atomically(path: Path, text: str) -> None:
    temporary = path.with_suffix(path.suffix + ".tmp")
    temporary.write_text(text)
    os.replace(temporary, path)


class EpisodeRecorder:
    def __init__(self, folder: Path | str):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.steps_path = self.folder / STEPS_FILE

    def start(self, episode: Episode) -> None:
        self.steps_path.write_text("")
        self.save(episode)

    def record(self, episode: Episode, step: Step, screen: Screen | None) -> None:
        if screen is not None and screen.image is not None:
            step.screenshot = f"step_{step.index:02d}.png"
            Image.fromarray(screen.image).save(self.folder / f"step_{step.index:02d}_raw.png")
            Image.fromarray(annotated(screen, step)).save(self.folder / step.screenshot)
        with self.steps_path.open("a") as handle:
            handle.write(json.dumps(step.to_dict()) + "\n")
            handle.flush()
            os.fsync(handle.fileno())
        self.save(episode)

    def save(self, episode: Episode) -> None:
        _write_atomically(self.folder / EPISODE_FILE, json.dumps(episode.to_dict(), indent=1))


def annotated(screen: Screen, step: Step) -> np.ndarray:
    picture = draw_elements(screen.image, screen.elements)
    caption = format_action(step.action) if step.action is not None else "no valid action"
    if not step.outcome.ok:
        caption += f"  ✗ {step.outcome.feedback}"
    return draw_touch(picture, step.outcome.point, step.outcome.end_point, caption)


def load_episode(folder: Path | str) -> Episode:
    """The episode as far as it got: from episode.json, or rebuilt from steps.jsonl after a crash."""
    folder = Path(folder)
    episode = Episode.from_dict(json.loads((folder / EPISODE_FILE).read_text()))
    lines = [line for line in (folder / STEPS_FILE).read_text().splitlines() if line.strip()]
    if len(lines) > len(episode.steps):
        episode.steps = [Step.from_dict(json.loads(line)) for line in lines]
    return episode
