"""The `periguru` command on photos (camera files + a rectifier): a photo of the phone is perceived
and acted on; a frame the rectifier refuses ends the episode as an error that says what to do."""

import json
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image
from rig_vision_frames import BESIDE, frame

PERIGURU = shutil.which("periguru")
pytestmark = [pytest.mark.slow, pytest.mark.skipif(PERIGURU is None, reason="the periguru command is not installed")]


def run(tmp_path, photo: np.ndarray, *overrides):
    Image.fromarray(photo).save(tmp_path / "photo.png")
    out = tmp_path / "run"
    done = subprocess.run(
        [
            PERIGURU,
            "+camera=files",
            f"camera.path={tmp_path / 'photo.png'}",
            "camera.loop=true",
            "+rectifier=markers",
            "task.id=news.open_top_story",
            "llm.name=scripted",
            *overrides,
            f"hydra.run.dir={out}",
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    return json.loads((out / "episode.json").read_text()), done


def test_a_photo_of_the_phone_is_perceived(tmp_path):
    episode, done = run(tmp_path, frame(BESIDE).image, "+llm.replies=['Function: Finish()']")
    assert episode["result"] == "finished", done.stdout + done.stderr
    assert "Morning Post" in episode["steps"][0]["prompt"]


def test_a_photo_without_the_phone_ends_the_episode_with_the_rectifiers_reason(tmp_path):
    table = np.full((1080, 1920, 3), 120, np.uint8)
    episode, done = run(tmp_path, table, "+llm.replies=['Function: Finish()']")
    assert episode["result"] == "error", done.stdout + done.stderr
    assert "no phone case in view" in episode["reason"] and not episode["steps"]
