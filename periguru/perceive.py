"""`periguru perceive IMAGE...`: perception alone on your own pictures, for checking what the LLM
would be shown. Each picture is rectified (`--rectifier`, identity by default: a screenshot), run
through the configured perception stages, and printed as the screen document (`--format document`),
one line per element (`labels`) or JSON (`json`); `--out DIR` writes DIR/<stem>.png (numbered boxes
coloured by class) and DIR/<stem>.json. The stages are composed from the same config as `periguru`'s,
with the same overrides: `+detector=yolov5`, `detector.model=mine.onnx`, `ocr.name=tesseract`, ...

Exit status: 0 every picture was perceived; 1 some failed (each is said, the rest still ran); 2 a
usage or config error, or no picture could be perceived; 3 a bug in a stage (its traceback is shown).
"""

from __future__ import annotations

import argparse
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .errors import PeriguruError
from .perceive_output import FORMATS, rendered, screen_record, write_files

if TYPE_CHECKING:
    import numpy as np
    from omegaconf import DictConfig

    from .perception.pipeline import Perception

PROG = "periguru perceive"
EXIT_OK, EXIT_SOME_FAILED, EXIT_USAGE, EXIT_BUG = 0, 1, 2, 3
EXIF_ORIENTATION = 0x0112


class UsageError(PeriguruError):
    """Wrong arguments: nothing was perceived."""


@dataclass
class Request:
    pictures: list[Path]
    format: str
    out: Path | None
    rectifier: str | None
    overrides: list[str] = field(default_factory=list)


def is_override(argument: str) -> bool:
    """A Hydra override (`+detector=yolov5`, `detector.model=x.onnx`, `~privacy`), not a picture."""
    return argument[:1] in "+~" or ("=" in argument and not Path(argument).exists())


def argument_parser(rectifiers: list[str]) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Perceive pictures of phone screens and print what the LLM would be shown.",
        epilog="Stage overrides as for `periguru`: +detector=yolov5, detector.model=mine.onnx, "
        "detector.classes=data.yaml, ocr.name=tesseract, icon_labeller.name=none, ... "
        "Exit status: 0 all perceived, 1 some failed, 2 usage/config error or none perceived, 3 a bug.",
    )
    parser.add_argument("inputs", nargs="*", metavar="IMAGE", help="pictures (files or folders of them)")
    parser.add_argument(
        "--format",
        choices=FORMATS,
        default="document",
        help="what to print: the screen document the LLM sees (default), one line per element, or JSON (one object a line)",
    )
    parser.add_argument("--out", type=Path, metavar="DIR", help="write DIR/<stem>.png (annotated) and DIR/<stem>.json")
    parser.add_argument(
        "--rectifier",
        choices=rectifiers,
        help="turn a camera photo into the screen first: markers (the phone case's ArUco markers) or "
        "contour (the screen's outline); default: the config's, identity (the picture is a screenshot)",
    )
    return parser


def parse_request(argv: list[str], rectifiers: list[str]) -> Request:
    args = argument_parser(rectifiers).parse_intermixed_args(argv)  # exits 2 with the usage on a wrong option
    pictures = [Path(a).expanduser() for a in args.inputs if not is_override(a)]
    overrides = [a for a in args.inputs if is_override(a)]
    if not pictures:
        raise UsageError("name at least one picture: periguru perceive IMAGE... (see --help)")
    if args.out is not None and args.out.exists() and not args.out.is_dir():
        raise UsageError(f"--out {args.out} is a file; give a folder (it is made if missing)")
    return Request(pictures, args.format, args.out, args.rectifier, overrides)


def checked(pictures: list[Path]) -> tuple[list[Path], list[tuple[Path, str]]]:
    """(the pictures to perceive, a folder's in name order; those that cannot be, with why). Only
    the files' headers are read here, so that a wrong name is said before any model loads."""
    from .cameras.files import IMAGE_SUFFIXES

    found: list[Path] = []
    refused: list[tuple[Path, str]] = []
    for path in pictures:
        if path.is_dir():
            images = sorted(p for p in path.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES)
            found.extend(images)
            if not images:
                refused.append((path, f"the folder {path} holds no pictures ({', '.join(IMAGE_SUFFIXES)})"))
        elif not path.exists():
            refused.append((path, f"no such file: {path}"))
        else:
            problem = header_problem(path)
            if problem:
                refused.append((path, problem))
            else:
                found.append(path)
    return found, refused


def header_problem(path: Path) -> str:
    """What is wrong with the picture's file as far as its header tells, "" when nothing is."""
    from PIL import Image, UnidentifiedImageError

    from .perception.image_checks import check_size

    try:
        with Image.open(path) as picture:
            check_size(*picture.size)
    except UnidentifiedImageError:
        return f"{path} is not an image file PIL can read (PNG, JPEG, ...)"
    except PeriguruError as error:
        return f"{path}: {error}"
    except (OSError, SyntaxError, ValueError) as error:
        return f"{path} could not be read: {error}"
    return ""


def composed(overrides: list[str]) -> DictConfig:
    """The config `periguru` would run with these overrides (plugins' config groups included)."""
    from hydra import compose, initialize_config_module

    from .cli import config_error_message, register_search_path
    from .config_store import store_schemas

    register_search_path()
    store_schemas()
    try:
        with initialize_config_module("periguru.conf", version_base="1.3"):
            return compose("periguru", overrides=overrides)
    except Exception as error:
        raise UsageError(f"the config is not valid: {config_error_message(error)}") from None


@dataclass
class Stages:
    rectifier: Any
    perception: Perception
    formatter: Any


def build(cfg: DictConfig, out: Path | None) -> Stages:
    from omegaconf import OmegaConf

    from .assembly import build_perception, stage_maker
    from .session import Session

    rig = OmegaConf.to_container(cfg.rig, resolve=True) if cfg.get("rig") else {}
    session = Session(run_dir=out or Path("."), seed=int(cfg.get("seed", 0)), rig=rig if isinstance(rig, dict) else {})
    make = stage_maker(cfg, session)
    return Stages(make("rectifier"), build_perception(make), make("formatter"))


def read_picture(path: Path) -> np.ndarray:
    """The picture as RGB uint8 (every check on the file before a pixel is used), upright as a
    camera photo's EXIF orientation says."""
    from PIL import Image

    from .cameras.files import read_upright
    from .perception.image_checks import read_image_file

    image = read_image_file(path)
    with Image.open(path) as picture:
        turned = picture.getexif().get(EXIF_ORIENTATION, 1) != 1
    return read_upright(path) if turned else image


def say(message: str) -> None:
    print(f"{PROG}: {message}", file=sys.stderr, flush=True)


class Stems:
    """Output names: the picture's stem, and -2, -3, ... for a second picture of the same stem."""

    def __init__(self) -> None:
        self.seen: dict[str, int] = {}

    def __call__(self, path: Path) -> str:
        count = self.seen.get(path.stem, 0) + 1
        self.seen[path.stem] = count
        return path.stem if count == 1 else f"{path.stem}-{count}"


def perceive_one(path: Path, stages: Stages, request: Request, stem: str) -> int:
    """Print (and write) one picture's result; returns its number of elements."""
    from .screen import Frame

    image = read_picture(path)
    screen_image = stages.rectifier.rectify(Frame(image, source=str(path)))
    screen = stages.perception.perceive(screen_image)
    document = stages.formatter.render(screen, []).screen_text
    record = screen_record(path, screen, document)
    print(rendered(request.format, screen, record), flush=True)
    if request.out is not None:
        write_files(request.out, stem, screen, record)
    return len(screen.order)


def perceive_command(argv: list[str]) -> int:
    from .logging_policy import quiet_third_party_loggers
    from .plugins import get_registry

    try:
        request = parse_request(argv, get_registry().names("rectifier"))
        pictures, refused = checked(request.pictures)
        for _, why in refused:
            say(f"error: {why}")
        if not pictures:
            return EXIT_USAGE
        chosen = [f"+rectifier={request.rectifier}"] if request.rectifier else []
        cfg = composed([*chosen, *request.overrides])
        quiet_third_party_loggers()
        stages = build(cfg, request.out)
    except PeriguruError as error:
        say(f"error: {error}")
        return EXIT_USAGE

    failed: list[Path] = [path for path, _ in refused]
    bug, done, stem_of, total = False, 0, Stems(), len(pictures)
    for index, path in enumerate(pictures, 1):
        where = f"[{index}/{total}] {path}" if total > 1 else str(path)
        if total > 1 and request.format != "json":
            print(f"==> {path} <==", flush=True)
        start = time.perf_counter()
        try:
            count = perceive_one(path, stages, request, stem_of(path))
        except PeriguruError as error:
            failed.append(path)
            say(f"{where}: error: {error}")
            continue
        except Exception as error:  # a bug in a stage: show where, go on with the other pictures
            traceback.print_exc()
            failed.append(path)
            bug = True
            say(f"{where}: internal error: {type(error).__name__}: {error}")
            continue
        done += 1
        if total > 1:
            say(f"{where}: {count} elements in {time.perf_counter() - start:.2f} s")
    if request.out is not None and done:
        say(f"wrote {done} annotated picture(s) and JSON file(s) to {request.out}")
    if failed:
        say(f"{len(failed)} of {len(failed) + done} picture(s) failed: {', '.join(str(p) for p in failed)}")
    if bug:
        return EXIT_BUG
    if failed:
        return EXIT_SOME_FAILED if done else EXIT_USAGE
    return EXIT_OK
