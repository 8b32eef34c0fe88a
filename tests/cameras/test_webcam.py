"""Camera `webcam` on video files recorded here (from the simulated phone, and from the MuJoCo rig's
camera when periguru-mujoco is installed), and what a user sees when the camera is not there."""

import json
import shutil
import subprocess
from pathlib import Path

import cv2
import numpy as np
import pytest

from periguru.cameras.webcam import WebcamCamera
from periguru.errors import HardwareError
from periguru.sim.tasks import get_task

PERIGURU = shutil.which("periguru")


def record(path: Path, frames: list[np.ndarray], fps: float = 5.0) -> Path:
    """An MJPG .avi of RGB frames (what a USB webcam typically sends)."""
    height, width = frames[0].shape[:2]
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), fps, (width, height))
    assert writer.isOpened()
    for frame in frames:
        writer.write(cv2.cvtColor(frame, cv2.COLOR_RGB2BGR))
    writer.release()
    return path


def phone_frames(count: int) -> list[np.ndarray]:
    phone = get_task("news.open_top_story").new_phone()
    frames = [phone.screenshot()]
    while len(frames) < count:
        phone.swipe(540, 1600, 540, 900)
        frames.append(phone.screenshot())
    return frames


def test_frames_of_a_video_file_come_back_as_rgb_in_order(tmp_path):
    frames = phone_frames(3)
    camera = WebcamCamera(source=str(record(tmp_path / "phone.avi", frames)), warmup_frames=1)
    second = camera.capture()
    assert second.image.shape == frames[1].shape and second.image.dtype == np.uint8
    assert second.source.startswith("webcam:")
    errors = [np.abs(second.image.astype(int) - f).mean() for f in frames]
    assert int(np.argmin(errors)) == 1 and errors[1] < 4  # JPEG-compressed, yet the right frame, in colour order
    camera.capture()
    with pytest.raises(HardwareError, match="has no more frames"):
        camera.capture()


def test_a_camera_index_that_does_not_exist_is_one_line_that_says_what_to_check():
    with pytest.raises(HardwareError) as error:
        WebcamCamera(source="7")
    message = str(error.value)
    assert "no camera at camera index 7" in message and "/dev/video7" in message and "USB cable" in message
    assert "\n" not in message


def test_a_missing_video_file_and_a_dead_stream_say_what_to_check(tmp_path):
    with pytest.raises(HardwareError, match="no video file"):
        WebcamCamera(source=str(tmp_path / "none.mp4"))
    not_video = tmp_path / "notes.txt"
    not_video.write_text("hello")
    with pytest.raises(HardwareError, match="cannot read the video file"):
        WebcamCamera(source=str(not_video))


@pytest.mark.slow
def test_the_command_with_a_missing_camera_is_one_line_and_rc_2(tmp_path):
    done = subprocess.run(
        [PERIGURU, "camera.name=webcam", "+camera.source=7", f"hydra.run.dir={tmp_path}"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1, done.stderr
    assert lines[0].startswith("periguru: error: there is no camera at camera index 7")


@pytest.mark.slow
def test_a_camera_that_stops_mid_episode_ends_it_and_keeps_the_steps(tmp_path):
    video = record(tmp_path / "two.avi", phone_frames(1) * 2)
    run = tmp_path / "run"
    done = subprocess.run(
        [
            PERIGURU,
            "camera.name=webcam",
            f"+camera.source={video}",
            "+camera.warmup_frames=0",
            "task.id=news.open_top_story",
            "llm.name=scripted",
            "+llm.replies=['Function: Scroll(\"down\")','Function: Scroll(\"down\")','Function: Scroll(\"down\")']",
            f"hydra.run.dir={run}",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    episode = json.loads((run / "episode.json").read_text())
    assert episode["result"] == "error" and "has no more frames" in episode["reason"], done.stdout + done.stderr
    assert len(episode["steps"]) == 2 and len((run / "steps.jsonl").read_text().splitlines()) == 2


@pytest.mark.slow
def test_frames_recorded_from_the_mujoco_rig_feed_the_markers_rectifier(tmp_path):
    pytest.importorskip("periguru_mujoco", reason="the MuJoCo rig: bash scripts/setup.sh --mujoco")
    from periguru.plugins import get_registry
    from periguru.rig.rectify_scoring import ssim
    from periguru_mujoco.rig import MujocoRig
    from periguru_mujoco.settings import RigSettings

    phone = get_task("news.open_top_story").new_phone()
    rig = MujocoRig(phone, RigSettings())
    video = record(tmp_path / "rig.avi", [rig.capture().image for _ in range(2)])
    frame = WebcamCamera(source=str(video), warmup_frames=1).capture()
    assert frame.image.shape[:2] == (1080, 1920)
    rectified = get_registry().create("rectifier", {"name": "markers"}).rectify(frame)
    reference = cv2.resize(phone.screenshot(), (rectified.shape[1], rectified.shape[0]), interpolation=cv2.INTER_AREA)
    assert ssim(rectified, reference) > 0.5
