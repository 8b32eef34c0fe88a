"""Detectors alone, scored as the paper's Table II: precision / recall / F1 at IoU 0.5, 0.75 and 0.95,
class-agnostic and with the class, one row per model, the paper's figures beside.

    python benchmarks/detector.py --json                                   # the shipped yolov5, screenshots
    python benchmarks/detector.py --screens camera --json                  # through the MuJoCo rig's camera
    python benchmarks/detector.py --screens real --json                    # the hand-labelled real screens
    python benchmarks/detector.py --screens camera --models baseline=runs/table2/none/gui-yolov5.onnx \\
        shape=runs/table2/shape/gui-yolov5.onnx colour=runs/table2/colour/gui-yolov5.onnx \\
        shape+colour=runs/table2/shape+colour/gui-yolov5.onnx
    python benchmarks/detector.py --detectors uied yolov5 --limit 40       # the classic-CV detector too

Screens (`--screens`):
- `sim`: every app's screens (and with the keyboard up) in held-out themes, from the phone's own
  screenshots. Truth: the phone's atomic widgets (text, icons, images, buttons, fields, switches,
  keys, system-bar contents; periguru.evaluation.widget_truths), not the list-item hints.
- `camera`: the same held-out screens (one theme each, no keyboard; benchmarks/rig.py's perception
  screens) shown on the `+rig=mujoco` rig, captured by its camera (`--camera WIDTH HEIGHT`, default
  the rig's 1920x1080; `--rig-setting POSE/LIGHT`, one of benchmarks/rig.py's poses and lights,
  default default/default) and rectified by its rectifier, with the same truth. Rendering is slow: the
  set is kept in `--cache DIR` (periguru.evaluation.camera_screens) and made once; the default folder
  is named after the settings, so a changed rig makes a new set.
- `real`: data/real_screens (periguru.evaluation.real_screens), reviewed labels only.

Models (`--models NAME=PATH.onnx ...`): each a row, run by the `yolov5` detector (`detector.model=`);
default the shipped model, row `yolov5`. The detector refines its boxes on the picture
(periguru/perception/yolo/refine.py); `--refine off` scores the model's own boxes, `--refine both`
adds a row `<row> unrefined` beside each. A row named baseline, shape, colour or shape+colour is
printed with the paper's row beneath it. `--detectors` adds other detectors' rows (e.g. `uied`).

The four variants of Table II, trained the same way but for `--augment` (see benchmarks/TABLE_II.md).
ALWAYS pass `--out`: without it the trainer overwrites the shipped model. Full size, from scratch,
the shipped model's recipe (about 50 min each on one core):

    for a in none shape colour shape+colour; do
      python -m periguru.training.yolo --images 2000 --val 100 --epochs 14 --seed 0 --threads 1 \\
          --varied 0 --augment $a --out runs/table2/$a
    done

Small, on a CPU in about 10 min each: the shipped model (itself trained without these
augmentations) fine-tuned on 400 screens for 3 epochs at a fine-tune's learning rate (one step
at the default 3e-3 took its validation F1@0.5 to 0.25), the same for every row (`none` is the control:
as much more training, no augmentation):

    for a in none shape colour shape+colour; do
      python -m periguru.training.yolo --init periguru/perception/yolo/weights/gui-yolov5.onnx \\
          --images 400 --val 40 --epochs 3 --lr 7e-4 --seed 0 --threads 1 --varied 0 --augment $a \\
          --out runs/table2-small/$a
    done

The last line of stdout is one JSON object: per row the class-agnostic scores (`"0.5": {precision,
recall, f1}`, ..., `latency_ms_p50`), `with_class` the same with the class, with `--screenshots` `screenshot` the same screens from the
phone's own screenshots, `paper_table_ii` the
paper's figures (`paper_source` says where from).
"""

from __future__ import annotations

import argparse
import hashlib
import itertools
import json
import os
import statistics
import sys
import time
from pathlib import Path
from types import SimpleNamespace

from rig import LIGHTS, POSES  # benchmarks/rig.py, next to this file

from periguru.errors import PeriguruError
from periguru.evaluation.detection_table import PAPER_SOURCE, PAPER_TABLE_II, DetectionCounts, table
from periguru.evaluation.held_out import HELD_OUT_THEMES
from periguru.evaluation.widget_truths import widget_truths
from periguru.perception.hints import HINTS
from periguru.plugins import get_registry

SIZE = (1080, 2340)
CAMERA_SCREENS = 40  # the camera set's default size (benchmarks/rig.py's full perception part)
RESERVED = {
    "screens",
    "screen_set",
    "rows",
    "models",
    "with_class",
    "truths",
    "camera",
    "paper_table_ii",
    "paper_source",
    "paper_yolov5",
    "refined",
    "screenshot",
    "error",
}
MODEL_FORM = "NAME=PATH.onnx (e.g. shape+colour=runs/table2/shape+colour/gui-yolov5.onnx)"


class ModelListError(ValueError):
    """A --models entry that cannot be a row; the message says which and why."""


def parse_models(items: list[str]) -> dict[str, Path]:
    """--models NAME=PATH.onnx ... as {row name: model file}, every entry checked."""
    models: dict[str, Path] = {}
    for item in items:
        name, sep, path = item.partition("=")
        name, path = name.strip(), path.strip()
        if not sep or not name or not path:
            raise ModelListError(f"--models takes {MODEL_FORM}, not {item!r}")
        if name in models:
            raise ModelListError(f"--models names the row {name!r} twice ({models[name]} and {path})")
        if name in RESERVED:
            raise ModelListError(f"--models: {name!r} is a key of the result, not a row name; call it otherwise")
        file = Path(path).expanduser()
        if file.suffix.lower() != ".onnx":
            raise ModelListError(f"--models {item}: {path} is not an ONNX file (.onnx); give {MODEL_FORM}")
        if not file.is_file():
            raise ModelListError(f"--models {item}: no model file at {file}")
        models[name] = file
    return models


UNREFINED = " unrefined"  # the suffix of a yolov5 row without box refinement (--refine both)


def _rows(detectors: list[str], models: dict[str, Path], refine: str = "on") -> dict[str, dict]:
    """Row name -> the detector's config: yolov5 is one row per model (the shipped one by default),
    with its boxes refined (`refine` on), not (off) or both, the unrefined row named '<row> unrefined'."""
    rows: dict[str, dict] = {}
    for name in detectors if "yolov5" in detectors or not models else [*detectors, "yolov5"]:
        if name != "yolov5":
            rows[name] = {"name": name}
            continue
        yolo = {row: {"name": "yolov5", "model": str(path)} for row, path in models.items()} or {
            "yolov5": {"name": "yolov5"}
        }
        for row, config in yolo.items():
            if refine in ("on", "both"):
                rows[row] = config
            if refine in ("off", "both"):
                rows[row + (UNREFINED if refine == "both" else "")] = {**config, "refine": False}
    return rows


# ------------------------------------------------------------------ the screens: (name, image, truths)
def simulated(args):
    from perception import samples  # the perception benchmark's screens, next to this file

    for name, phone in samples(None, args.themes, 2, SIZE, args.seed, True):
        yield name, phone.screenshot(), widget_truths(phone)


def real(args):
    from periguru.evaluation import real_screens

    yield from real_screens.screens(args.real_root, ids=args.ids)


def camera_settings(args) -> dict:
    """How the camera set is made: the rig `+rig=mujoco` composes at the camera's size in one of
    rig.py's poses and lights, its camera and rectifier, the screens and their truth, the code."""
    from omegaconf import OmegaConf
    from rig import composed, settings_grid  # benchmarks/rig.py, next to this file

    width, height = args.camera
    cfg = composed("periguru", ["+rig=mujoco"])
    rectifier = OmegaConf.to_container(cfg.rectifier, resolve=True)
    return {
        "rig_setting": args.rig_setting,
        "rig": dict(settings_grid(False, width, height))[args.rig_setting],
        "camera": OmegaConf.to_container(cfg.camera, resolve=True),
        "rectifier": get_registry().effective("rectifier", {**rectifier, "width": SIZE[0], "height": SIZE[1]}),
        "screens": "benchmarks/rig.py perception_samples: every app screen once, held-out themes, no keyboard",
        "themes": list(HELD_OUT_THEMES),
        "seed": args.seed,
        "truth": "periguru.evaluation.widget_truths",
        "code": code_digest(),
    }


def code_digest() -> str:
    """A digest of the code that makes the frames (the MuJoCo rig, the rectifiers): a set rendered
    by other code is not reused."""
    import periguru.rectifiers

    try:
        import periguru_mujoco
    except ImportError:
        raise PeriguruError("--screens camera needs the MuJoCo rig: pip install -e plugins/mujoco") from None
    digest = hashlib.sha1()
    for package in (periguru_mujoco, periguru.rectifiers):
        folder = Path(package.__file__).parent
        for path in sorted(folder.rglob("*.py")):
            digest.update(path.relative_to(folder).as_posix().encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()[:12]


def default_cache(settings: dict) -> Path:
    digest = hashlib.sha1(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:10]
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    width, height = settings["rig"]["camera"]["width"], settings["rig"]["camera"]["height"]
    setting = settings["rig_setting"].replace("/", "-")
    return base / "periguru" / "camera_screens" / f"{width}x{height}-{setting}-seed{settings['seed']}-{digest}"


def camera(args):
    os.environ.setdefault("MUJOCO_GL", "egl")
    from rig import camera_route, new_rig, perception_samples
    from tqdm import tqdm

    from periguru.evaluation.camera_screens import cached_screens, capture_screens

    settings = camera_settings(args)
    folder = Path(args.cache) if args.cache else default_cache(settings)
    count = args.limit or CAMERA_SCREENS

    def make(skip: int):
        capture, rectifier = camera_route(SIZE)  # what +rig=mujoco captures (a burst) and rectifies with
        screens = perception_samples(SimpleNamespace(seed=args.seed, perception_screens=count))
        rig = lambda phone: new_rig(phone, settings["rig"], seed=args.seed)
        return capture_screens(itertools.islice(screens, skip, None), rig, rectifier, widget_truths, capture)

    with tqdm(desc=f"camera set {folder}: frames made", file=sys.stderr, mininterval=2, unit="frame") as bar:
        screens = cached_screens(folder, settings, count, make, on_screen=lambda _: bar.update(1))
    args.camera_report = {
        "width": args.camera[0],
        "height": args.camera[1],
        "cache": str(folder),
        "refused": sum(bool(s.refused) for s in screens),
    }
    for screen in screens:
        if screen.refused:
            print(f"camera: {screen.name}: the rectifier refused the frame: {screen.refused}", file=sys.stderr)
        yield screen.name, screen.image, screen.truths


def camera_screenshots(args, names: list[str]):
    """The camera set's screens (`names`, in its order) from the phone's own screenshots."""
    from rig import perception_samples

    samples = perception_samples(SimpleNamespace(seed=args.seed, perception_screens=len(names)))
    for expected, (name, phone) in zip(names, samples):
        if name != expected:
            raise PeriguruError(
                f"the camera set's screen {expected!r} is not the screen rig.py renders there ({name!r})"
            )
        yield name, phone.screenshot(), widget_truths(phone)


SOURCES = {"sim": simulated, "camera": camera, "real": real}


def score(detectors: dict, source, limit: int, names: list[str]):
    """Each detector over the screens: ({row: DetectionCounts}, {row: detection ms}); `names`
    gets the screens' names."""
    counts = {row: DetectionCounts() for row in detectors}
    times: dict[str, list[float]] = {row: [] for row in detectors}
    for name, image, truths in source:
        for row, detector in detectors.items():
            found = []
            if image is not None:  # None: a camera frame the rectifier refused
                start = time.perf_counter()
                found = [(e.cls, e.box) for e in detector.detect(image) if e.cls not in HINTS]
                times[row].append((time.perf_counter() - start) * 1000)
            counts[row].add(truths, found)
        names.append(name)
        if limit and len(names) >= limit:
            break
    return counts, times


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="end with one JSON line (always printed)")
    parser.add_argument("--screens", choices=tuple(SOURCES), default="sim")
    parser.add_argument("--models", nargs="*", default=[], metavar="NAME=PATH.onnx", help="yolov5 rows")
    parser.add_argument("--detectors", nargs="*", default=["yolov5"], help="detectors (yolov5: one row per model)")
    parser.add_argument("--themes", nargs="*", default=list(HELD_OUT_THEMES), help="--screens sim: themes")
    parser.add_argument("--limit", type=int, default=0, help=f"stop after this many screens (camera: {CAMERA_SCREENS})")
    parser.add_argument("--camera", type=int, nargs=2, default=(1920, 1080), metavar=("WIDTH", "HEIGHT"))
    parser.add_argument(
        "--rig-setting",
        default="default/default",
        metavar="POSE/LIGHT",
        help=f"--screens camera: benchmarks/rig.py's camera pose ({', '.join(POSES)}) and light ({', '.join(LIGHTS)})",
    )
    parser.add_argument(
        "--screenshots",
        action="store_true",
        help="--screens camera: also the same screens from the phone's own screenshots (what the camera costs)",
    )
    parser.add_argument(
        "--refine",
        choices=("on", "off", "both"),
        default="on",
        help="yolov5 rows with their boxes refined on the picture (the detector's default), without, or both",
    )
    parser.add_argument("--cache", default="", help="--screens camera: the set's folder (made once, read back)")
    parser.add_argument("--real-root", help="--screens real: the real screens' folder (default data/real_screens)")
    parser.add_argument("--ids", nargs="*", help="--screens real: only these screens")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    pose, _, light = args.rig_setting.partition("/")
    if pose not in POSES or light not in LIGHTS:
        parser.error(
            f"--rig-setting takes POSE/LIGHT, a pose of {', '.join(POSES)} and a light of {', '.join(LIGHTS)}, not {args.rig_setting!r}"
        )
    try:
        models = parse_models(args.models)
    except ModelListError as error:
        parser.error(str(error))
    registry = get_registry()
    rows = _rows(args.detectors, models, args.refine)
    names: list[str] = []
    try:  # a model that is no detector, a camera set made otherwise, a broken label file, no rig installed
        detectors = {row: registry.create("detector", config) for row, config in rows.items()}
        counts, times = score(detectors, SOURCES[args.screens](args), args.limit, names)
        if args.screenshots and names:
            shot_counts, _ = score(detectors, camera_screenshots(args, names), len(names), [])
    except PeriguruError as error:
        print(f"detector benchmark: {error}", file=sys.stderr)
        print(json.dumps({"error": str(error)}))
        return 1
    screens = len(names)
    if not screens:
        print(json.dumps({"error": f"no {args.screens} screens to score"}))
        return 1
    result: dict = {
        "screens": screens,
        "screen_set": args.screens,
        "truths": next(iter(counts.values())).truths,
        "rows": list(rows),
        "models": {row: config.get("model") or config["name"] for row, config in rows.items()},
        "refined": {row: config.get("refine", True) for row, config in rows.items() if config["name"] == "yolov5"},
    }
    for row in detectors:
        latency = statistics.median(times[row][1:] or times[row]) if times[row] else None
        result[row] = {**counts[row].scores(), "latency_ms_p50": round(latency, 1) if latency is not None else None}
    result["with_class"] = {row: counts[row].scores(with_class=True) for row in detectors}
    if args.screens == "camera":
        result["camera"] = args.camera_report
        if args.screenshots:
            result["screenshot"] = {row: shot_counts[row].scores() for row in detectors}
    result["paper_table_ii"] = PAPER_TABLE_II
    result["paper_source"] = PAPER_SOURCE
    result["paper_yolov5"] = PAPER_TABLE_II["shape+colour"]  # the paper's best row
    where = {"sim": "screenshots", "camera": "screens through the camera", "real": "real screens"}[args.screens]
    for with_class in (False, True):
        scores = {row: counts[row].scores(with_class) for row in detectors}
        kind = "the class right too" if with_class else "class-agnostic"
        print(table(scores, f"Detection on {screens} {where} ({kind}), P / R / F1:") + "\n")
    if args.screens == "camera" and args.screenshots:
        scores = {row: shot_counts[row].scores() for row in detectors}
        print(table(scores, f"The same {screens} screens from the phone's screenshots (class-agnostic):", paper=False))
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
