"""A test set through the camera: simulated screens shown on a rig, captured, rectified back into
screenshot-sized pictures, and kept with the screens' ground truth.

Rendering is slow, so a set lives in a folder, made once and read back:

    set.json        {"settings": {...how it was made...}, "screens": ["000", "001", ...]}
    000.png         the rectified picture (RGB, the phone's screenshot size)
    000.json        {"name": "news/home/forest-dark", "refused": "", "truths": [{cls, box, text, rank}, ...]}

A frame the rectifier refuses is kept too (no picture, `refused` says why): a detector scores
nothing on it. A folder made with other settings is never mixed in: `cached_screens` says so.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from ..errors import PeriguruError
from ..geometry import Box
from .scoring import Truth

SET_FILE = "set.json"


class CameraSetError(PeriguruError):
    """A camera test set folder that cannot be used; the message says why and what to do."""


class Rig(Protocol):
    """What a rig must do for the set: show a simulated phone and capture a camera frame of it."""

    def show(self, phone: Any) -> None: ...

    def capture(self) -> Any: ...

    def close(self) -> None: ...


@dataclass
class CameraScreen:
    name: str
    image: np.ndarray | None  # rectified RGB picture of the screen; None when the rectifier refused
    truths: list[Truth] = field(default_factory=list)
    refused: str = ""  # the rectifier's reason when it refused the frame


def capture_screens(
    samples: Iterable[tuple[str, Any]],
    new_rig: Callable[[Any], Rig],
    rectifier: Any,
    truths_of: Callable[[Any], list[Truth]],
    capture: Callable[[Any], Any] | None = None,
) -> Iterator[CameraScreen]:
    """Each (name, phone) shown on one rig (made by `new_rig` from the first phone, closed at the
    end), its frame (`capture(rig)`, default `rig.capture()`) rectified by `rectifier.rectify(frame)`,
    with `truths_of(phone)`."""
    rig = None
    try:
        for name, phone in samples:
            if rig is None:
                rig = new_rig(phone)
            rig.show(phone)
            frame = capture(rig) if capture is not None else rig.capture()
            truths = truths_of(phone)
            try:
                image = rectifier.rectify(frame)
            except PeriguruError as error:
                yield CameraScreen(name, None, truths, refused=str(error) or type(error).__name__)
                continue
            yield CameraScreen(name, np.ascontiguousarray(image), truths)
    finally:
        if rig is not None:
            rig.close()


def _truth_json(truth: Truth) -> dict[str, Any]:
    box = truth.box
    return {
        "cls": truth.cls,
        "box": [round(float(v), 2) for v in (box.x0, box.y0, box.x1, box.y1)],
        "text": truth.text,
        "rank": truth.rank,
        "readable": truth.readable,
    }


def _truth_of(record: dict[str, Any]) -> Truth:
    return Truth(
        record["cls"], Box(*record["box"]), record.get("text", ""), record.get("rank", 0), record.get("readable", True)
    )


def _comparable(settings: dict[str, Any]) -> Any:
    return json.loads(json.dumps(settings, sort_keys=True))  # tuples and lists alike, as the file has them


def _differences(made: Any, asked: Any, where: str = "") -> list[str]:
    """Where two settings differ, as 'key.path: made X, asked Y'."""
    if isinstance(made, dict) and isinstance(asked, dict):
        out = []
        for key in sorted(set(made) | set(asked), key=str):
            out += _differences(made.get(key, "(none)"), asked.get(key, "(none)"), f"{where}.{key}" if where else key)
        return out
    return [] if made == asked else [f"{where or 'settings'}: made with {made!r}, asked for {asked!r}"]


def _read_index(folder: Path) -> dict[str, Any] | None:
    path = folder / SET_FILE
    if not path.exists():
        return None
    try:
        index = json.loads(path.read_text())
        if not isinstance(index, dict) or not isinstance(index.get("screens"), list):
            raise ValueError("no 'screens' list")
    except (OSError, ValueError) as error:
        raise CameraSetError(
            f"{path}: not a camera test set index ({error}); delete the folder to make it again"
        ) from None
    return index


def write_screen(folder: Path, stem: str, screen: CameraScreen) -> None:
    from PIL import Image

    if screen.image is not None:
        Image.fromarray(screen.image).save(folder / f"{stem}.png")
    record = {"name": screen.name, "refused": screen.refused, "truths": [_truth_json(t) for t in screen.truths]}
    (folder / f"{stem}.json").write_text(json.dumps(record, ensure_ascii=False) + "\n")


def read_screen(folder: Path, stem: str) -> CameraScreen:
    from PIL import Image

    path = folder / f"{stem}.json"
    try:
        record = json.loads(path.read_text())
        truths = [_truth_of(t) for t in record["truths"]]
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise CameraSetError(f"{path}: cannot be read ({error}); delete {folder} to make the set again") from None
    image = None
    if not record.get("refused"):
        picture = folder / f"{stem}.png"
        if not picture.exists():
            raise CameraSetError(f"{picture} is missing; delete {folder} to make the set again")
        with Image.open(picture) as opened:
            image = np.asarray(opened.convert("RGB"))
    return CameraScreen(record.get("name", stem), image, truths, record.get("refused", ""))


def read_set(folder: str | Path, settings: dict[str, Any] | None = None) -> list[CameraScreen]:
    """The screens of the set in `folder`; with `settings`, only if it was made with those."""
    folder = Path(folder)
    index = _read_index(folder)
    if index is None:
        raise CameraSetError(f"{folder}: no camera test set there (no {SET_FILE})")
    if settings is not None and index.get("settings") != _comparable(settings):
        changed = "; ".join(_differences(index.get("settings"), _comparable(settings))[:6])
        raise CameraSetError(
            f"{folder} holds a camera test set made with other settings ({changed}): "
            "pass another folder or delete this one"
        )
    return [read_screen(folder, stem) for stem in index["screens"]]


def cached_screens(
    folder: str | Path,
    settings: dict[str, Any],
    count: int,
    make: Callable[[int], Iterable[CameraScreen]],
    on_screen: Callable[[CameraScreen], None] | None = None,
) -> list[CameraScreen]:
    """The first `count` screens of the set in `folder`, made with `settings` (any JSON value that
    says how frames are made). Screens the folder does not hold yet come from `make(skip)`, which
    yields the set's screens after its first `skip`, and are written as they come, so an interrupted
    run keeps what it made. `on_screen` is told of each screen made."""
    folder = Path(folder)
    index = _read_index(folder)
    if index is None:
        folder.mkdir(parents=True, exist_ok=True)
        index = {"settings": _comparable(settings), "screens": []}
        (folder / SET_FILE).write_text(json.dumps(index, indent=1) + "\n")
    screens = read_set(folder, settings)[:count]
    if len(screens) < count:
        for screen in make(len(screens)):
            stem = f"{len(index['screens']):03d}"
            write_screen(folder, stem, screen)
            index["screens"].append(stem)
            (folder / SET_FILE).write_text(json.dumps(index, indent=1) + "\n")
            screens.append(screen)
            if on_screen is not None:
                on_screen(screen)
            if len(screens) >= count:
                break
    return screens
