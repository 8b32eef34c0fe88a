"""Writes an episode to disk as it happens: one JSON line and one annotated picture per step, and the
camera's frame of the step where a camera (not the phone's own screenshot) saw the phone."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
from PIL import Image

from .actions import format_action
from .annotate import draw_elements, draw_touch
from .episode import Episode, Step
from .privacy.secrets import scrub_data
from .screen import Frame, Screen

STEPS_FILE = "steps.jsonl"
EPISODE_FILE = "episode.json"


def _write_atomically(path: Path, text: str) -> None:
    temporary = path.with_suffix(path.suffix + ".tmp")
    temporary.write_text(text)
    os.replace(temporary, path)


def _save_image(path: Path, image: np.ndarray, **options) -> None:
    """A picture that a reader (the report, the video) never sees half-written."""
    temporary = path.with_name(path.name + ".tmp")
    Image.fromarray(image).save(temporary, format="JPEG" if path.suffix == ".jpg" else "PNG", **options)
    os.replace(temporary, path)


def camera_file(index: int) -> str:
    return f"step_{index:02d}_camera.jpg"


def is_camera_view(frame: Frame | None, screen: Screen | None) -> bool:
    """The frame is a camera's picture, not the rectified screen itself (as the screenshot camera's is)."""
    if frame is None or frame.image is None:
        return False
    if screen is None or screen.image is None:
        return True
    if frame.image is screen.image or frame.image.shape != screen.image.shape:
        return frame.image is not screen.image
    return not np.array_equal(frame.image, screen.image)


class EpisodeRecorder:
    def __init__(self, folder: Path | str):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.steps_path = self.folder / STEPS_FILE

    def start(self, episode: Episode) -> None:
        self.steps_path.write_text("")
        self.save(episode)

    def record(self, episode: Episode, step: Step, screen: Screen | None, frame: Frame | None = None) -> None:
        if screen is not None and screen.image is not None:
            step.screenshot = f"step_{step.index:02d}.png"
            _save_image(self.folder / f"step_{step.index:02d}_raw.png", screen.image)
            _save_image(self.folder / step.screenshot, annotated(screen, step))
        if is_camera_view(frame, screen):
            _save_image(self.folder / camera_file(step.index), frame.image, quality=90)
        with self.steps_path.open("a") as handle:
            handle.write(json.dumps(scrub_data(step.to_dict())) + "\n")  # no API key is ever written
            handle.flush()
            os.fsync(handle.fileno())
        self.save(episode)

    def save(self, episode: Episode) -> None:
        _write_atomically(self.folder / EPISODE_FILE, json.dumps(scrub_data(episode.to_dict()), indent=1))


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
