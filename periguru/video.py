"""An episode as a video (the paper's demo): each step's camera view with the action drawn on it,
beside the rectified screen the agent perceived, written from the episode folder to `episode.mp4`.

    python -m periguru.video RUN_DIR        # any recorded episode, also one that crashed midway

Frames come from what the recorder kept: `step_NN_camera.jpg` (the camera frame, when a camera
other than the screenshot saw the phone) and `step_NN.png` (the screen with its elements and the
touch). The touch is drawn on the camera frame where the phone case's markers give the screen's
perspective. OpenCV writes MPEG-4 (`mp4v`, in every opencv-python-headless); when `ffmpeg` is on
PATH the file is re-encoded to H.264, which browsers play inline.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
from PIL import Image

from .actions import format_action
from .annotate import draw_touch
from .episode import Episode, Step
from .errors import PeriguruError
from .geometry import Point
from .recorder import camera_file, load_episode

VIDEO_FILE = "episode.mp4"


def _read(path: Path) -> np.ndarray | None:
    return np.asarray(Image.open(path).convert("RGB")) if path.exists() else None


def _to_frame(point: Point | None, quad, screen_size: tuple[int, int]) -> Point | None:
    """A point of the rectified screen in camera pixels, through the quad's perspective."""
    if point is None or quad is None:
        return None
    sx, sy = quad.size[0] / screen_size[0], quad.size[1] / screen_size[1]
    inverse = np.linalg.inv(quad.homography)
    x, y = cv2.perspectiveTransform(np.array([[[point.x * sx, point.y * sy]]], np.float64), inverse)[0, 0]
    return Point(float(x), float(y))


def _locate(camera: np.ndarray):
    """The screen's quad in a camera frame, from the phone case's markers; None where they do not give one."""
    try:
        from .rectifiers.markers import MarkersRectifier

        return MarkersRectifier().locate(camera)
    except Exception:  # no markers rectifier, no markers in view: the touch is drawn on the screen only
        return None


def _caption(step: Step) -> str:
    call = format_action(step.action) if step.action is not None else "no valid action"
    feedback = step.outcome.feedback or ("done" if step.outcome.ok else "failed")
    return f"Step {step.index + 1}: {call} - {feedback if step.outcome.ok else 'FAILED: ' + feedback}"[:110]


def _fit(image: np.ndarray, height: int) -> np.ndarray:
    width = max(2, round(image.shape[1] * height / image.shape[0]))
    return cv2.resize(image, (width, height), interpolation=cv2.INTER_AREA)


def step_picture(folder: Path, step: Step, height: int) -> np.ndarray | None:
    """One step's frame: the camera view with the touch, beside the annotated screen (or the screen alone)."""
    screen = _read(folder / step.screenshot) if step.screenshot else None
    camera = _read(folder / camera_file(step.index))
    if screen is None and camera is None:
        return None
    parts = []
    if camera is not None:
        raw = _read(folder / f"step_{step.index:02d}_raw.png")
        size = (
            (raw.shape[1], raw.shape[0])
            if raw is not None
            else (screen.shape[1], screen.shape[0])
            if screen is not None
            else (1080, 2340)
        )
        quad = _locate(camera)
        point = _to_frame(step.outcome.point, quad, size)
        end = _to_frame(step.outcome.end_point, quad, size)
        parts.append(_fit(draw_touch(camera, point, end, _caption(step)), height))
    if screen is not None:
        parts.append(_fit(screen, height))
    gap = np.full((height, 8, 3), 24, np.uint8)
    joined = parts[0]
    for part in parts[1:]:
        joined = np.concatenate([joined, gap, part], axis=1)
    return joined


def _verdict_card(episode: Episode, size: tuple[int, int]) -> np.ndarray:
    verdict = {True: "SUCCESS", False: "FAILURE", None: "no success check"}[episode.success]
    text = f"{verdict}: {episode.result} after {len(episode.steps)} steps"
    card = np.full((size[1], size[0], 3), 32, np.uint8)
    return draw_touch(card, None, None, text)


def _pad(image: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Centred on a dark canvas of `size` (width, height): every frame of a video has one size."""
    canvas = np.full((size[1], size[0], 3), 24, np.uint8)
    h, w = min(image.shape[0], size[1]), min(image.shape[1], size[0])
    y, x = (size[1] - h) // 2, (size[0] - w) // 2
    canvas[y : y + h, x : x + w] = image[:h, :w]
    return canvas


def _h264(source: Path, target: Path) -> bool:
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        return False
    done = subprocess.run(
        [
            ffmpeg,
            "-y",
            "-loglevel",
            "error",
            "-i",
            str(source),
            "-c:v",
            "libx264",
            "-pix_fmt",
            "yuv420p",
            "-movflags",
            "+faststart",
            str(target),
        ],
        capture_output=True,
        text=True,
    )
    return done.returncode == 0 and target.exists() and target.stat().st_size > 0


def write_episode_video(
    folder: Path | str, path: Path | str | None = None, seconds_per_step: float = 1.5, fps: int = 10, height: int = 720
) -> Path:
    """`episode.mp4` in the episode folder (or `path`): one still per step for `seconds_per_step`,
    then the verdict; returns the file written."""
    folder = Path(folder)
    if not (folder / "episode.json").exists():
        raise PeriguruError(f"{folder} holds no recorded episode (no episode.json): give the folder of a run")
    episode = load_episode(folder)
    pictures = [p for p in (step_picture(folder, step, height) for step in episode.steps) if p is not None]
    if not pictures:
        raise PeriguruError(
            f"the episode in {folder} kept no pictures (a run with keep_screens off, or no "
            f"step finished): nothing to make a video of"
        )
    width = max(p.shape[1] for p in pictures)
    size = (width + width % 2, height + height % 2)
    pictures.append(_verdict_card(episode, size))
    target = Path(path) if path else folder / VIDEO_FILE
    draft = target.with_name(target.stem + ".mp4v.mp4")
    writer = cv2.VideoWriter(str(draft), cv2.VideoWriter_fourcc(*"mp4v"), fps, size)
    if not writer.isOpened():
        raise PeriguruError(
            "OpenCV could not open an MPEG-4 video writer (mp4v); reinstall opencv-python-headless, which ships one"
        )
    try:
        for picture in pictures:
            still = cv2.cvtColor(_pad(picture, size), cv2.COLOR_RGB2BGR)
            for _ in range(max(1, round(seconds_per_step * fps))):
                writer.write(still)
    finally:
        writer.release()
    encoded = target.with_name(target.stem + ".h264.mp4")
    if _h264(draft, encoded):
        os.replace(encoded, target)
        draft.unlink()
    else:
        os.replace(draft, target)
    return target


def main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description="Write episode.mp4 for a recorded episode folder.")
    parser.add_argument("folder", type=Path)
    parser.add_argument("--seconds-per-step", type=float, default=1.5)
    parser.add_argument("--height", type=int, default=720)
    args = parser.parse_args(argv)
    try:
        print(write_episode_video(args.folder, seconds_per_step=args.seconds_per_step, height=args.height))
    except PeriguruError as error:
        print(f"periguru.video: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
