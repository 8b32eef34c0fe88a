"""The episode as the camera saw it: the recorder keeps the camera frame beside the rectified screen,
the report shows both, and episode.mp4 draws each touch where it lands in the camera's view."""

import json
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest

from periguru.actions import Tap
from periguru.bench.html_report import write_episode_report
from periguru.episode import Episode, Outcome, Step
from periguru.geometry import Point
from periguru.recorder import EpisodeRecorder, camera_file
from periguru.rig.phone_case import PhoneCase
from periguru.screen import Frame, Screen
from periguru.sim.runtime.phone import Phone
from periguru.video import write_episode_video

PX_PER_MM = 5.0
FRAME_SIZE = (1280, 960)


def photographed_case(screenshot: np.ndarray, case: PhoneCase):
    """The phone in its marker plate, seen obliquely: a printed-sheet picture warped by a known
    perspective (no rig needed). Returns the frame and the screen-pixel → frame-pixel homography."""
    left, top, _, _ = case.sheet_extent_mm()
    sheet = cv2.cvtColor(case.marker_sheet(PX_PER_MM), cv2.COLOR_GRAY2RGB)
    x0, y0 = round(-left * PX_PER_MM), round(-top * PX_PER_MM)
    w, h = round(case.screen_width_mm * PX_PER_MM), round(case.screen_height_mm * PX_PER_MM)
    sheet[y0 : y0 + h, x0 : x0 + w] = cv2.resize(screenshot, (w, h), interpolation=cv2.INTER_AREA)
    sh, sw = sheet.shape[:2]
    source = np.float32([[0, 0], [sw, 0], [sw, sh], [0, sh]])
    target = np.float32([[430, 60], [850, 90], [900, 900], [380, 880]])
    to_frame = cv2.getPerspectiveTransform(source, target)
    frame = cv2.warpPerspective(sheet, to_frame, FRAME_SIZE, borderValue=(90, 80, 70))
    screen_to_sheet = np.array([[w / case.screen_width_px, 0, x0], [0, h / case.screen_height_px, y0], [0, 0, 1]])
    return frame, to_frame @ screen_to_sheet


def recorded_episode(folder, camera: bool):
    phone = Phone("news", size=(1080, 2340))
    shot = phone.screenshot()
    case = PhoneCase()
    frame_image, screen_to_frame = photographed_case(shot, case) if camera else (shot, None)
    recorder = EpisodeRecorder(folder)
    episode = Episode(task="open the top story", task_id="news.test", app="news")
    recorder.start(episode)
    touch = Point(540, 700)
    for index in range(2):
        step = Step(
            index=index,
            prompt="p",
            reply="Function: Tap(1)",
            action=Tap(1),
            outcome=Outcome(True, "done", point=touch, changed=True),
        )
        episode.steps.append(step)
        recorder.record(episode, step, Screen.of_image(shot), Frame(frame_image, source="test"))
    episode.result, episode.success = "finished", True
    recorder.save(episode)
    return touch, screen_to_frame


@pytest.mark.slow
def test_a_screenshot_frame_is_not_kept_twice(tmp_path):
    recorded_episode(tmp_path, camera=False)
    assert (tmp_path / "step_00.png").exists() and not (tmp_path / camera_file(0)).exists()
    assert "class='camera'" not in write_episode_report(tmp_path).read_text()


@pytest.mark.slow
def test_the_camera_frame_is_kept_and_shown_beside_the_rectified_screen(tmp_path):
    recorded_episode(tmp_path, camera=True)
    kept = cv2.imread(str(tmp_path / camera_file(1)))
    assert kept.shape == (FRAME_SIZE[1], FRAME_SIZE[0], 3)
    assert not list(tmp_path.glob("*.tmp"))
    write_episode_video(tmp_path)
    page = write_episode_report(tmp_path).read_text()
    assert f"src='{camera_file(0)}'" in page and "rectified screen" in page and "<video" in page


def red_centroid(image_bgr: np.ndarray) -> np.ndarray:
    b, g, r = (image_bgr[..., k].astype(int) for k in range(3))
    ys, xs = np.nonzero((r > 200) & (g < 60) & (b > 40) & (b < 130))
    assert len(xs) > 50, "no touch ring in the picture"
    return np.array([xs.mean(), ys.mean()])


@pytest.mark.slow
def test_the_video_draws_the_touch_where_it_lands_in_the_camera_view(tmp_path):
    touch, screen_to_frame = recorded_episode(tmp_path, camera=True)
    path = write_episode_video(tmp_path, seconds_per_step=1.0, fps=5, height=480)
    video = cv2.VideoCapture(str(path))
    frames = []
    while True:
        ok, image = video.read()
        if not ok:
            break
        frames.append(image)
    assert len(frames) == 3 * 5  # two steps and the verdict, one second each
    first = frames[0]
    scale = 480 / FRAME_SIZE[1]
    camera_part = first[:, : round(FRAME_SIZE[0] * scale)]
    expected = cv2.perspectiveTransform(np.array([[[touch.x, touch.y]]], np.float64), screen_to_frame)[0, 0] * scale
    assert np.linalg.norm(red_centroid(camera_part) - expected) < 6
    assert first.shape[1] > camera_part.shape[1] + 100  # the rectified screen beside it


@pytest.mark.slow
def test_a_video_is_made_from_the_command_line_and_an_empty_folder_says_why(tmp_path):
    recorded_episode(tmp_path / "run", camera=False)
    done = subprocess.run(
        [sys.executable, "-m", "periguru.video", str(tmp_path / "run")],
        capture_output=True,
        text=True,
        timeout=300,
        env=dict(os.environ),
    )
    assert done.returncode == 0, done.stderr
    assert cv2.VideoCapture(str(tmp_path / "run" / "episode.mp4")).isOpened()
    empty = subprocess.run(
        [sys.executable, "-m", "periguru.video", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=300,
        env=dict(os.environ),
    )
    assert empty.returncode == 2 and "no recorded episode" in empty.stderr and "Traceback" not in empty.stderr


@pytest.mark.slow
def test_agent_video_true_writes_the_video_after_the_verdict(tmp_path):
    from hydra import compose, initialize_config_module

    from periguru.runner import run_task

    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=["task.id=news.open_top_story", "llm.name=oracle", "agent.video=true"])
    episode = run_task(cfg, tmp_path, quiet=True)
    assert episode.success
    video = cv2.VideoCapture(str(tmp_path / "episode.mp4"))
    assert video.isOpened() and video.get(cv2.CAP_PROP_FRAME_COUNT) == (len(episode.steps) + 1) * 15
    assert not (tmp_path / camera_file(0)).exists()  # the screenshot camera: no second copy of the screen


@pytest.mark.slow
def test_a_rig_episode_writes_its_video_with_the_camera_frames(tmp_path, calibrated_rig_env):
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "periguru.cli",
            f"hydra.run.dir={tmp_path}",
            "+rig=mujoco",
            "task.id=news.open_top_story",
            "llm.name=oracle",
            "agent.video=true",
        ],
        capture_output=True,
        text=True,
        timeout=1200,
        env=calibrated_rig_env,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    episode = json.loads((tmp_path / "episode.json").read_text())
    assert episode["steps"] and all((tmp_path / camera_file(s["index"])).exists() for s in episode["steps"])
    video = cv2.VideoCapture(str(tmp_path / "episode.mp4"))
    assert video.isOpened() and video.get(cv2.CAP_PROP_FRAME_COUNT) == (len(episode["steps"]) + 1) * 15
    ok, first = video.read()
    assert ok and first.shape[1] > first.shape[0]  # the landscape camera view beside the portrait screen
    assert "class='camera'" in write_episode_report(tmp_path).read_text()
