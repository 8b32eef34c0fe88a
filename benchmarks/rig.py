"""The MuJoCo rig, measured: taps, rectification, calibration, perception through the camera, the
oracle's Execution SR and the time physics and rendering take per step.

    python benchmarks/rig.py --json             # everything
    python benchmarks/rig.py --quick --json     # fewer settings, taps, screens and tasks: a few minutes
    python benchmarks/rig.py --parts taps rectify --json

- taps: over several camera poses and lights, the arm (calibrated the peripheral way, through the
  camera) taps the centres of randomly chosen interactive elements all over the screens it meets;
  a hit is a touch that registers inside the element. `tap_error_px_p95`: where the touch registered,
  from the element's centre; `sim_s_per_tap`: simulated seconds per tap.
- rectify: the camera frames of the same settings rectified by the `markers` rectifier: the found
  screen corners against the true ones (projected through the MuJoCo camera), and SSIM of the
  rectified screen against the phone's own screenshot.
- calibration: the calibrated screen → arm mapping against the scene's true one, in mm.
- perception: perception F1 @ IoU 0.5 on the same screens (benchmarks/perception.py's samples, held-out
  themes) through camera + rectifier and from screenshots, side by side.
- oracle: `oracle` through camera + arm over the single + multi suites (periguru-bench's execution
  route); `wall_ms_per_step_p50`: camera + actuator time per step (render and physics; perception excluded).

A part whose API is not there (the plugin periguru-mujoco not installed, a function not written yet)
prints null for its keys and says why on stderr. The last line of stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import copy
import importlib.util
import json
import math
import statistics
import sys
import tempfile
import time
import traceback
from pathlib import Path

import numpy as np

KEYS = (
    "tap_hit_rate",
    "tap_error_px_p95",
    "rectify_corner_error_px_p95",
    "rectify_ssim_p50",
    "calibration_error_mm",
    "perception_f1_camera",
    "perception_f1_screenshot",
    "oracle_execution_sr",
    "sim_s_per_tap",
    "wall_ms_per_step_p50",
)
PART_KEYS = {
    "taps": ("tap_hit_rate", "tap_error_px_p95", "sim_s_per_tap"),
    "rectify": ("rectify_corner_error_px_p95", "rectify_ssim_p50"),
    "calibration": ("calibration_error_mm",),
    "perception": ("perception_f1_camera", "perception_f1_screenshot"),
    "oracle": ("oracle_execution_sr", "wall_ms_per_step_p50"),
}
# Camera poses and lights (RigSettings overrides); every tap, rectify and calibration figure covers
# their product, on top of the `rig:` section +rig=mujoco composes ("default"). Positions are metres in
# the table frame, the phone's centre at the origin; the camera looks along the phone's long side, so
# a sideways step loses a marker (the phone fills the frame's width).
POSES = {
    "default": {},
    "steeper": {"camera": {"position": [-0.05, 0.0, 0.31]}},
    "oblique": {"camera": {"position": [-0.10, 0.0, 0.30], "roll_deg": 1.5}},
}
LIGHTS = {
    "default": {},
    "dim": {"light": {"ambient": 0.12, "lamp_strength": 0.3}, "camera": {"exposure_ev": -0.5, "noise": 3.0}},
    "glare": {"light": {"glare_strength": 0.45, "glare_at": [0.45, 0.35], "glare_radius": 0.1}},
}
APPS = ("news", "shop", "chirp", "bazaar", "campus", "lingo")


class MissingApi(Exception):
    """A part cannot run yet: what it needs has not landed (the message says what)."""


def _merge(base: dict, extra: dict) -> dict:
    out = copy.deepcopy(base)
    for key, value in extra.items():
        out[key] = _merge(out.get(key, {}), value) if isinstance(value, dict) else value
    return out


def composed(name: str, overrides: list[str]):
    """The config `periguru` / `periguru-bench` would run with these overrides (plugins' config
    groups, such as rig/, found as the command line finds them)."""
    from hydra import compose, initialize_config_module

    from periguru.cli import register_search_path
    from periguru.config_store import store_schemas

    register_search_path()
    store_schemas()
    with initialize_config_module("periguru.conf", version_base=None):
        return compose(name, overrides=overrides)


def configured_rig() -> dict:
    """The `rig:` section `+rig=mujoco` composes (what periguru-bench runs); {} without the group."""
    try:
        from omegaconf import OmegaConf

        return OmegaConf.to_container(composed("periguru", ["+rig=mujoco"]).rig, resolve=True)
    except Exception as error:
        print(f"rig benchmark: +rig=mujoco does not compose ({error}); using RigSettings' defaults", file=sys.stderr)
        return {}


def settings_grid(quick: bool, width: int, height: int) -> list[tuple[str, dict]]:
    poses = list(POSES.items())[:2] if quick else list(POSES.items())
    lights = list(LIGHTS.items())[:2] if quick else list(LIGHTS.items())
    base = _merge(configured_rig(), {"camera": {"width": width, "height": height}})
    return [
        (f"{pose}/{light}", _merge(_merge(base, pose_change), light_change))
        for pose, pose_change in poses
        for light, light_change in lights
    ]


def percentile(values, q: float) -> float | None:
    if not values:
        return None
    return float(np.percentile(np.asarray(values, float), q))


# ---------------------------------------------------------------------- what the other parts provide
def rig_api():
    if importlib.util.find_spec("periguru_mujoco") is None:
        raise MissingApi("the MuJoCo rig is not installed (plugins/mujoco: bash scripts/setup.sh --mujoco)")
    try:
        from periguru_mujoco.rig import MujocoRig
        from periguru_mujoco.settings import RigSettings
    except ImportError as error:
        raise MissingApi(f"periguru_mujoco has no rig yet ({error})") from error
    return MujocoRig, RigSettings


def new_rig(phone, overrides: dict, seed: int = 0):
    MujocoRig, RigSettings = rig_api()
    return MujocoRig(phone, RigSettings.from_dict(overrides), seed=seed)


def show(rig, phone) -> None:
    """Put another simulated phone (same size) on the rig's glass."""
    if hasattr(rig, "show"):
        rig.show(phone)
        return
    rig.phone = phone
    rig.shown_version = None


def calibrate(rig):
    """The rig calibrated the peripheral way (the arm taps a grid on the calibration screen, the camera
    finds the dots, a homography): a function screen px (u, v) → arm (x, y) metres, and the calibration."""
    try:
        from periguru_mujoco.calibrate import calibrate as calibrate_rig
    except ImportError as error:
        raise MissingApi(f"periguru_mujoco has no calibration yet ({error})") from error
    calibration = calibrate_rig(rig, markers_rectifier((rig.phone.width, rig.phone.height)))
    width, height = rig.phone.width, rig.phone.height
    return (lambda u, v: calibration.to_arm(u, v, width, height)), calibration


LIGHT = {"how": ""}  # the rectifier's light correction (--light; "": the rectifier's own default)


def markers_rectifier(size: tuple[int, int]):
    try:
        from periguru.rectifiers.markers import MarkersRectifier
    except ImportError as error:
        raise MissingApi(f"no markers rectifier yet ({error})") from error
    light = {"light": LIGHT["how"]} if LIGHT["how"] else {}
    return MarkersRectifier(width=size[0], height=size[1], **light)


def rectify_scoring():
    try:
        from periguru.rig.rectify_scoring import corner_errors_px, ssim
    except ImportError as error:
        raise MissingApi(f"rig-vision's rectification scores are not there yet ({error})") from error
    return corner_errors_px, ssim


def true_corners(rig) -> np.ndarray:
    """The glass's four corners (top-left, clockwise) in the camera frame's pixels, through the
    MuJoCo camera's pose and field of view (pixel-edge coordinates, as ScreenQuad's)."""
    if hasattr(rig, "screen_corners_in_frame"):
        return np.asarray(rig.screen_corners_in_frame(), float)
    import mujoco

    mujoco.mj_forward(rig.model, rig.data)
    cam = rig.camera_id
    width, height = rig.settings.camera.width, rig.settings.camera.height
    focal = (height / 2) / math.tan(math.radians(float(rig.model.cam_fovy[cam])) / 2)
    position = np.array(rig.data.cam_xpos[cam])
    rotation = np.array(rig.data.cam_xmat[cam]).reshape(3, 3)
    w, h = rig.phone.width, rig.phone.height
    out = []
    for u, v in ((0, 0), (w, 0), (w, h), (0, h)):
        x, y, z = rotation.T @ (rig.screen_to_world(u, v) - position)
        out.append((width / 2 + focal * x / -z, height / 2 - focal * y / -z))
    return np.array(out)


def phone_for(app: str, theme: str = "light", size=(1080, 2340), seed: int = 0):
    from periguru.sim.runtime.phone import Phone

    return Phone(app, theme=theme, size=size, seed=seed)


def clickable_boxes(phone):
    boxes = []
    for node in phone.nodes():
        if not node.clickable:
            continue
        box = node.hit.clipped(phone.width, phone.height) if node.hit else node.bounds
        if box.width >= 8 and box.height >= 8:
            boxes.append(box)
    return boxes


# ---------------------------------------------------------------------- the parts
def part_taps_rectify_calibration(args, parts: set[str], bar) -> dict:
    """Taps, rectification and calibration share their rigs: one per (pose, light)."""
    from periguru.errors import PeriguruError
    from periguru.geometry import Point

    out: dict = {}
    hits, errors, sim_s, taps, tap_wall_s = [], [], 0.0, 0, []
    corner_errors, ssims, calibration_mm, refused = [], [], [], 0
    missing = None  # why taps and calibration cannot run (an API not there yet)
    calibration_failed: list[str] = []
    rng = np.random.default_rng(args.seed)
    grid = settings_grid(args.quick, args.width, args.height)
    for k, (name, overrides) in enumerate(grid):
        phone = phone_for(APPS[k % len(APPS)], seed=args.seed)
        rig = new_rig(phone, overrides, seed=args.seed + k)
        try:
            if "rectify" in parts:
                corner_errors_px, ssim = rectify_scoring()
                rectifier = markers_rectifier((phone.width, phone.height))
                for app in APPS[: args.screens_per_setting]:
                    show(rig, phone_for(app, seed=args.seed))
                    frame = rig.capture()
                    try:
                        quad = rectifier.locate(frame.image)
                        rectified = rectifier.rectify(frame)
                    except PeriguruError as error:
                        print(f"rectify: {name}/{app}: refused: {error}", file=sys.stderr)
                        refused += 1
                    else:
                        corner_errors.extend(corner_errors_px(quad.homography, true_corners(rig), quad.size).tolist())
                        ssims.append(ssim(rectified, rig.phone.screenshot()))
                    bar.update(1)
                show(rig, phone)
            if parts & {"taps", "calibration"} and missing is None:
                try:
                    to_arm, _ = calibrate(rig)
                except MissingApi as error:
                    missing = str(error)
                    continue
                except PeriguruError as error:  # this pose and light cannot be calibrated: said, and counted
                    print(f"calibration: {name}: failed: {error}", file=sys.stderr)
                    calibration_failed.append(name)
                    bar.update(args.taps_per_setting if "taps" in parts else 0)
                    continue
                if "calibration" in parts:
                    for u in np.linspace(0.1, 0.9, 5) * phone.width:
                        for v in np.linspace(0.1, 0.9, 9) * phone.height:
                            guess, truth = np.array(to_arm(u, v)), np.array(rig.true_screen_to_arm(u, v))
                            calibration_mm.append(float(np.linalg.norm(guess - truth)) * 1000)
                if "taps" in parts:
                    for _ in range(args.taps_per_setting):
                        boxes = clickable_boxes(rig.phone)
                        if not boxes:
                            show(rig, phone_for(APPS[int(rng.integers(len(APPS)))], seed=args.seed))
                            continue
                        box = boxes[int(rng.integers(len(boxes)))]
                        centre = box.center
                        started, wall = float(rig.data.time), time.perf_counter()
                        taps += 1
                        bar.update(1)
                        try:
                            log = rig.tap(*to_arm(centre.x, centre.y))
                        except PeriguruError as error:  # out of reach: a miss, with its reason
                            print(f"taps: {name}: {error}", file=sys.stderr)
                            hits.append(False)
                            continue
                        sim_s += float(rig.data.time) - started
                        tap_wall_s.append(time.perf_counter() - wall)
                        down = log.down_point
                        hits.append(down is not None and box.contains(Point(*down)))
                        if not hits[-1]:
                            where = (
                                "did not register" if down is None else f"registered at ({down[0]:.0f}, {down[1]:.0f})"
                            )
                            print(
                                f"taps: {name}: missed {box.rounded()} (centre {centre.x:.0f}, {centre.y:.0f}): "
                                f"{where}",
                                file=sys.stderr,
                            )
                        if down is not None:
                            errors.append(math.dist(down, (centre.x, centre.y)))
        finally:
            rig.close()
    if missing is not None:
        print(f"rig benchmark: taps, calibration: not measured: {missing}", file=sys.stderr)
        parts = parts - {"taps", "calibration"}
    if "taps" in parts:
        out.update(
            tap_hit_rate=sum(hits) / len(hits) if hits else None,
            tap_error_px_p95=percentile(errors, 95),
            sim_s_per_tap=sim_s / taps if taps else None,
            taps=taps,
            taps_unregistered=taps - len(errors),
            tap_wall_s_p50=float(statistics.median(tap_wall_s)) if tap_wall_s else None,
        )
    if "rectify" in parts:
        out.update(
            rectify_corner_error_px_p95=percentile(corner_errors, 95),
            rectify_ssim_p50=float(statistics.median(ssims)) if ssims else None,
            rectified_screens=len(ssims),
            rectify_refused=refused,
        )
    if "calibration" in parts:
        out.update(
            calibration_error_mm=float(statistics.mean(calibration_mm)) if calibration_mm else None,
            calibration_error_mm_max=max(calibration_mm) if calibration_mm else None,
            calibration_failed=calibration_failed,
        )
    out["settings"] = [name for name, _ in grid]
    return out


def perception_samples(args):
    spec = importlib.util.spec_from_file_location("perception_benchmark", Path(__file__).with_name("perception.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    from periguru.evaluation.held_out import HELD_OUT_THEMES

    found = module.samples(None, list(HELD_OUT_THEMES), 1, (1080, 2340), args.seed, keyboards=False)
    for k, (name, phone) in enumerate(found):
        if k >= args.perception_screens:
            return
        yield name, phone


def camera_route(size: tuple[int, int]):
    """What `+rig=mujoco` captures and rectifies with: the mujoco camera's burst and the rectifier's
    config node (its defaults unless the group sets them; --light overrides the light correction)."""
    from periguru.plugins import get_registry

    try:
        from periguru_mujoco.camera import BURST, burst_capture
    except ImportError as error:
        raise MissingApi(f"periguru_mujoco has no camera yet ({error})") from error
    try:
        from omegaconf import OmegaConf

        cfg = composed("periguru", ["+rig=mujoco"])
        camera = OmegaConf.to_container(cfg.camera, resolve=True)
        rectifier = OmegaConf.to_container(cfg.rectifier, resolve=True)
    except Exception as error:
        print(f"rig benchmark: +rig=mujoco does not compose ({error}); markers with its defaults", file=sys.stderr)
        camera, rectifier = {}, {"name": "markers"}
    rectifier.update(width=size[0], height=size[1], **({"light": LIGHT["how"]} if LIGHT["how"] else {}))
    burst = int(camera.get("burst", BURST))
    return (lambda rig: burst_capture(rig, burst)), get_registry().create("rectifier", rectifier)


def part_perception(args, bar) -> dict:

    from periguru.assembly import PERCEPTION_STAGES
    from periguru.errors import PeriguruError
    from periguru.evaluation.scoring import score_screen, summary, truths_from_nodes
    from periguru.perception.pipeline import Perception
    from periguru.plugins import get_registry
    from periguru.screen import Screen

    cfg = composed("periguru", [])
    registry = get_registry()
    perceive = Perception(*(registry.create(stage, cfg[stage]) for stage in PERCEPTION_STAGES)).perceive
    rig, capture, rectifier = None, None, None
    camera_scores, shot_scores, refused = [], [], 0
    try:
        for name, phone in perception_samples(args):
            if rig is None:
                rig = new_rig(phone, settings_grid(True, args.width, args.height)[0][1], seed=args.seed)
                capture, rectifier = camera_route((phone.width, phone.height))
            show(rig, phone)
            truths, items = truths_from_nodes(phone.hierarchy(), (phone.width, phone.height))
            shot_scores.append(score_screen(perceive(phone.screenshot()), truths, items))
            try:
                rectified = rectifier.rectify(capture(rig))
            except PeriguruError as error:  # a refused frame counts as a screen with nothing found
                print(f"perception: {name}: the rectifier refused the frame: {error}", file=sys.stderr)
                refused += 1
                camera_scores.append(
                    score_screen(Screen(image=None, width=phone.width, height=phone.height), truths, items)
                )
                bar.update(1)
                continue
            camera_scores.append(score_screen(perceive(rectified), truths, items))
            bar.update(1)
    finally:
        if rig is not None:
            rig.close()
    if not shot_scores:
        raise MissingApi("no screens were rendered")
    return {
        "perception_f1_camera": summary(camera_scores)["element_f1_50"],
        "perception_f1_screenshot": summary(shot_scores)["element_f1_50"],
        "perception_screens": len(shot_scores),
        "perception_frames_refused": refused,
    }


def part_oracle(args) -> dict:
    rig_api()

    from periguru.bench.results import load_results
    from periguru.bench.runner import run_benchmark

    overrides = [
        "+rig=mujoco",
        *([f"++rectifier.light={args.light}"] if args.light else []),
        "llm.name=oracle",
        "bench.suites=[single,multi]",
        "bench.routes=[execution]",
        "bench.name=rig-benchmark",
        f"++rig.camera.width={args.width}",
        f"++rig.camera.height={args.height}",
    ]
    if args.tasks:
        overrides.append(f"bench.limit={args.tasks}")
    try:
        cfg = composed("bench", overrides)
    except Exception as error:
        raise MissingApi(f"the config group +rig=mujoco does not compose yet ({error})") from error
    if str(cfg.camera.name) != "mujoco" or str(cfg.actuator.name) != "mujoco":
        raise MissingApi(f"+rig=mujoco gave camera {cfg.camera.name} and actuator {cfg.actuator.name}, not the rig")
    from omegaconf import OmegaConf

    try:
        from periguru_mujoco.calibrate import ensure_calibrated
    except ImportError as error:
        raise MissingApi(f"periguru_mujoco has no calibration yet ({error})") from error
    rig = new_rig(phone_for("news"), OmegaConf.to_container(cfg.rig, resolve=True), seed=args.seed)
    try:
        ensure_calibrated(rig)  # the saved calibration of this rig, or a fresh one (simulation only)
    finally:
        rig.close()
    out_dir = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="rig-bench-oracle-"))
    summary = run_benchmark(cfg, out_dir, progress=True)
    rates = [summary.get("exec_sr_single"), summary.get("exec_sr_multi")]
    counts = [summary.get("n_single", 0), summary.get("n_multi", 0)]
    solved = sum(r * n for r, n in zip(rates, counts) if r is not None)
    per_step = []
    for steps in out_dir.glob("episodes/*/steps.jsonl"):
        for line in steps.read_text().splitlines():
            if line.strip():
                timings = json.loads(line).get("timings", {})
                if "camera" in timings:
                    per_step.append(timings["camera"] + timings.get("actuator", 0.0))
    return {
        "oracle_execution_sr": solved / sum(counts) if sum(counts) else None,
        "wall_ms_per_step_p50": float(statistics.median(per_step)) if per_step else None,
        "oracle_exec_sr_single": rates[0],
        "oracle_exec_sr_multi": rates[1],
        "oracle_tasks": sum(counts),
        "oracle_failed": sorted(r.task_id for r in load_results(out_dir) if not r.success),
        "oracle_run": str(out_dir),
    }


def run_part(name: str, call, results: dict) -> None:
    started = time.perf_counter()
    try:
        results.update(call())
    except MissingApi as missing:
        print(f"rig benchmark: {name}: not measured: {missing}", file=sys.stderr)
    except Exception:
        print(f"rig benchmark: {name}: failed:\n{traceback.format_exc()}", file=sys.stderr)
    results.setdefault("part_s", {})[name] = round(time.perf_counter() - started, 1)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="end with one JSON line (always printed)")
    parser.add_argument(
        "--quick", action="store_true", help="2 poses x 2 lights, 25 taps each, 8 perception screens, 3 tasks a suite"
    )
    parser.add_argument("--parts", nargs="*", default=list(PART_KEYS), choices=list(PART_KEYS))
    parser.add_argument(
        "--limit",
        "--tasks",
        dest="tasks",
        type=int,
        default=None,
        help="oracle tasks per suite (default all 36 + 36; --quick 3)",
    )
    parser.add_argument("--taps-per-setting", type=int, default=None, help="default 100 (--quick 25)")
    parser.add_argument(
        "--screens-per-setting", type=int, default=None, help="rectified screens (default 6, --quick 3)"
    )
    parser.add_argument("--perception-screens", type=int, default=None, help="default 40 (--quick 8)")
    parser.add_argument("--width", type=int, default=1920, help="camera resolution (the rig's default 1920x1080)")
    parser.add_argument("--height", type=int, default=1080)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--light",
        default="",
        help="the markers rectifier's light correction: none, gain, flat_field, unsharp, all (default: the "
        "rectifier's own, gain)",
    )
    parser.add_argument("--out", default="", help="folder for the oracle's benchmark run (default a temporary one)")
    args = parser.parse_args(argv)
    quick = args.quick
    args.tasks = args.tasks if args.tasks is not None else (3 if quick else 0)
    args.taps_per_setting = args.taps_per_setting or (25 if quick else 100)
    args.screens_per_setting = min(args.screens_per_setting or (3 if quick else 6), len(APPS))
    args.perception_screens = args.perception_screens or (8 if quick else 40)
    parts = set(args.parts)
    LIGHT["how"] = args.light

    from tqdm import tqdm

    results: dict = {}
    shared = parts & {"taps", "rectify", "calibration"}
    if shared:
        grid = len(settings_grid(quick, args.width, args.height))
        total = grid * (
            (args.taps_per_setting if "taps" in shared else 0)
            + (args.screens_per_setting if "rectify" in shared else 0)
        )
        with tqdm(
            total=total, desc="taps and rectified frames", file=sys.stderr, dynamic_ncols=True, mininterval=2
        ) as bar:
            run_part("+".join(sorted(shared)), lambda: part_taps_rectify_calibration(args, shared, bar), results)
    if "perception" in parts:
        with tqdm(
            total=args.perception_screens, desc="perception", file=sys.stderr, dynamic_ncols=True, mininterval=2
        ) as bar:
            run_part("perception", lambda: part_perception(args, bar), results)
    if "oracle" in parts:
        run_part("oracle", lambda: part_oracle(args), results)
    ordered = {key: results.get(key) for key in KEYS}
    ordered.update({k: v for k, v in results.items() if k not in ordered})
    for key, value in ordered.items():
        value = round(value, 4) if isinstance(value, float) else value
        ordered[key] = value
        if not args.json:
            print(f"{key:30} {value}")
    print(json.dumps(ordered))
    return 0


if __name__ == "__main__":
    sys.exit(main())
