"""Perception against ground truth: the simulated phone's screens in held-out themes, or real screens.

    python benchmarks/perception.py --json
    python benchmarks/perception.py --screens real --json

`--screens sim` (the default): every screen of every app (and, where a screen has a text field,
that screen with the soft keyboard open) is rendered in held-out themes; perception's elements are
matched to the phone's hierarchy by IoU. `--screens real`: the hand-labelled real screenshots of
data/real_screens (a development set, see its README), scored by the same code. Both report
`max_prediction_ratio`, the most elements perception reported on one screen per labelled element,
and with --verbose each screen's misses and false alarms (each with why: a loose box, absorbed
into a larger element, split, in a picture, nothing there), worst screens last, and their counts.
The last line of stdout is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

import yaml

from periguru.evaluation import real_screens
from periguru.evaluation.held_out import HELD_OUT_THEMES
from periguru.evaluation.scoring import GROUPS, match, score_screen, summary, truths_from_nodes
from periguru.perception.pipeline import Perception
from periguru.plugins import get_registry

STAGES = ("detector", "ocr", "icon_labeller", "clusterer", "sorter")
DEFAULTS = {
    "detector": "uied",
    "ocr": "rapidocr",
    "icon_labeller": "classifier",
    "clusterer": "dbscan",
    "sorter": "xycut",
}


def _rendered(phone) -> bool:
    try:
        phone.screenshot()
        return True
    except Exception as exc:  # a screen that needs state it was not given
        print(f"skipped {phone.app.id}/{phone.screen_name}: {exc}", file=sys.stderr)
        return False


def _tap(phone, node) -> None:
    phone.tap(node.bounds.center.x, node.bounds.center.y)


def samples(apps, themes, per_screen, size, seed, keyboards):
    """(name, phone) for every screen an app starts on, the screen its first list item opens,
    and, with `keyboards`, each of those with its first text field focused."""
    from periguru.sim.runtime.phone import Phone
    from periguru.sim.spec.apps import app_ids, get_app

    k, seen = 0, set()
    for app in apps or app_ids():
        for screen in get_app(app).screens:
            for _ in range(per_screen):
                theme = themes[k % len(themes)]
                k += 1
                phone = Phone(app, theme=theme, size=size, seed=seed, start=screen)
                variants = []
                if _rendered(phone):
                    variants.append((f"{app}/{screen}/{theme}", phone))
                    item = next((n for n in phone.nodes() if n.vins == "ListItem" and n.on_tap), None)
                    if item is not None:
                        opened = Phone(app, theme=theme, size=size, seed=seed, start=screen)
                        _tap(opened, item)
                        if (
                            opened.screen_name != screen
                            and (app, opened.screen_name, theme) not in seen
                            and _rendered(opened)
                        ):
                            variants.append((f"{app}/{screen}>{opened.screen_name}/{theme}", opened))
                for name, shown in variants:
                    seen.add((app, shown.screen_name, theme))
                    yield name, shown
                    field = next((n for n in shown.nodes() if n.vins == "EditText" and n.on_tap), None)
                    if keyboards and field is not None:
                        _tap(shown, field)
                        if shown.keyboard_visible and _rendered(shown):
                            yield f"{name}/keyboard", shown


def fits(screen, truths) -> list[tuple[str, float, float, float]]:
    """(class, IoU, height ratio, width ratio: perceived over true) of each pair matched at IoU 0.5."""
    elements = [e for e in screen.walk() if e.cls not in GROUPS]
    pairs = match([t.box for t in truths], [e.box for e in elements], 0.5)
    return [
        (
            truths[i].cls,
            truths[i].box.iou(elements[j].box),
            elements[j].box.height / truths[i].box.height,
            elements[j].box.width / truths[i].box.width,
        )
        for i, j in pairs
    ]


def miss_kind(truth, predictions) -> str:
    """Why a truth went unmatched at IoU 0.5: a box of another convention over it (IoU 0.3-0.5),
    taken into a larger element, split into smaller ones, or nothing there."""
    boxes = [e.box for e in predictions]
    if any(truth.box.iou(b) >= 0.3 for b in boxes):
        return "loose"
    if any(b.ioa(truth.box) >= 0.8 and b.area > 2 * truth.box.area for b in boxes):
        return "absorbed"
    if any(truth.box.ioa(b) >= 0.8 and b.area < 0.5 * truth.box.area for b in boxes):
        return "split"
    return "nothing" if not any(truth.box.intersection(b) > 0 for b in boxes) else "overlap"


def false_alarm_kind(element, truths) -> str:
    """Why a prediction went unmatched: a loose box, one covering several truths, inside a
    labelled picture (text or specks of an image), a part of a truth, or nothing labelled there."""
    boxes = [t.box for t in truths]
    if any(element.box.iou(b) >= 0.3 for b in boxes):
        return "loose"
    if sum(element.box.ioa(b) >= 0.7 and b.area < 0.7 * element.box.area for b in boxes) >= 2:
        return "merged"
    inside = [t for t in truths if t.box.ioa(element.box) >= 0.8 and t.box.area > 2 * element.box.area]
    if any(t.cls == "Image" for t in inside):
        return "in_picture"
    if inside:
        return "part"
    return "nothing" if not any(element.box.intersection(b) > 0 for b in boxes) else "overlap"


def print_fits(found: list[tuple[str, float, float, float]]) -> None:
    """How well matched boxes fit, class by class: why a screen set scores low at IoU 0.75."""
    print("box fit of the pairs matched at IoU 0.5 (ratios: perceived / true):", file=sys.stderr)
    for cls in sorted({f[0] for f in found}):
        rows = [f for f in found if f[0] == cls]
        ious = [f[1] for f in rows]
        print(
            f"   {cls:16} {len(rows):5} pairs  IoU median {statistics.median(ious):.2f}  "
            f">= 0.75 {sum(v >= 0.75 for v in ious) / len(ious):.0%}  "
            f"height x{statistics.median(f[2] for f in rows):.2f}  width x{statistics.median(f[3] for f in rows):.2f}",
            file=sys.stderr,
        )


def simulated(args):
    """(name, image, truths, list items) of the simulated phone's screens."""
    size = tuple(args.size)
    for name, phone in samples(args.apps, args.themes, args.per_screen, size, args.seed, not args.no_keyboard):
        truths, items = truths_from_nodes(phone.hierarchy(), size)
        yield name, phone.screenshot(), truths, items


def real(args):
    """(name, image, truths, no list items) of the labelled real screens."""
    for name, image, truths in real_screens.screens(args.real_root, ids=args.ids):
        yield name, image, truths, []


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="end with one JSON line (always printed)")
    parser.add_argument("--screens", choices=("sim", "real"), default="sim", help="simulated or real screens")
    parser.add_argument("--real-root", help="the real screens' folder (default data/real_screens)")
    parser.add_argument("--ids", nargs="*", help="with --screens real: only these screens")
    parser.add_argument("--apps", nargs="*", help="app ids (default: all)")
    parser.add_argument("--themes", nargs="*", default=list(HELD_OUT_THEMES))
    parser.add_argument("--per-screen", type=int, default=2, help="themes each screen is rendered in")
    parser.add_argument("--size", type=int, nargs=2, default=(1080, 2340))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--no-keyboard", action="store_true")
    parser.add_argument("--limit", type=int, default=0, help="stop after this many screens")
    parser.add_argument("--verbose", action="store_true", help="print misses and false alarms")
    for stage in STAGES:
        parser.add_argument(f"--{stage}", default=DEFAULTS[stage])
    parser.add_argument(
        "--set",
        nargs="*",
        default=[],
        metavar="STAGE.PARAM=VALUE",
        help="a stage parameter, e.g. ocr.det_side=640 (YAML values)",
    )
    args = parser.parse_args(argv)

    configs = {s: {"name": getattr(args, s)} for s in STAGES}
    for item in args.set:
        key, _, value = item.partition("=")
        stage, _, param = key.partition(".")
        if stage not in configs or not param or not value:
            parser.error(f"--set takes STAGE.PARAM=VALUE with STAGE one of {', '.join(STAGES)}, not {item!r}")
        configs[stage][param] = yaml.safe_load(value)
    registry = get_registry()
    perception = Perception(*(registry.create(s, configs[s]) for s in STAGES))
    scores, latencies, cpu_times, stage_times = [], [], [], {}
    warm = False
    ratios, offenders, found = [], [], []
    try:
        for name, image, truths, items in (real if args.screens == "real" else simulated)(args):
            if not warm:  # models load on the first call: not part of any screen's latency
                perception.perceive(image)
                warm = True
            start, cpu = time.perf_counter(), time.process_time()
            screen = perception.perceive(image)
            latencies.append((time.perf_counter() - start) * 1000)
            cpu_times.append((time.process_time() - cpu) * 1000)
            for stage, ms in screen.timings.items():
                stage_times.setdefault(stage, []).append(ms)
            score = score_screen(screen, truths, items)
            scores.append(score)
            ratios.append((score.predictions / max(1, score.truths), name))
            offenders.append(
                (
                    len(score.missed) + len(score.spurious),
                    name,
                    score,
                    latencies[-1],
                    screen if args.verbose else None,
                    truths,
                )
            )
            if args.verbose:
                found += fits(screen, truths)
            if args.limit and len(scores) >= args.limit:
                break
    except real_screens.LabelError as exc:
        print(json.dumps({"error": str(exc)}))
        return 1
    if args.verbose:
        kinds: dict[str, int] = {}
        for _, name, score, ms, screen, truths in sorted(offenders, key=lambda o: o[0]):
            print(
                f"{name}: {score.matched[0.5]}/{score.truths} matched, {len(score.spurious)} spurious, "
                f"{score.predictions} predicted, {ms:.0f} ms",
                file=sys.stderr,
            )
            elements = [e for e in screen.walk() if e.cls not in GROUPS]
            for t in score.missed:
                kind = f"miss {t.cls} {miss_kind(t, elements)}"
                kinds[kind] = kinds.get(kind, 0) + 1
                print(f"   {kind}: {t.text[:40]!r} {t.box.rounded()}", file=sys.stderr)
            for e in score.spurious:
                kind = f"false {e.cls} {false_alarm_kind(e, truths)}"
                kinds[kind] = kinds.get(kind, 0) + 1
                print(f"   {kind}: {e.text[:40]!r} {e.box.rounded()}", file=sys.stderr)
        print("losses by kind (loose: IoU 0.3-0.5, another box convention):", file=sys.stderr)
        for kind, count in sorted(kinds.items(), key=lambda k: -k[1]):
            print(f"   {count:5} {kind}", file=sys.stderr)
        if found:
            print_fits(found)
    if not scores:
        print(json.dumps({"error": "no screens were rendered"}))
        return 1
    result = summary(scores)
    ordered = sorted(latencies)
    result.update(
        {
            "latency_ms_p50": round(statistics.median(latencies), 1),
            "latency_ms_p95": round(ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))], 1),
            "stage_ms_p50": {s: round(statistics.median(v), 1) for s, v in stage_times.items()},
            # CPU time of the whole process (all threads): a shared machine's load does not inflate it
            "cpu_ms_p50": round(statistics.median(cpu_times), 1),
            "load_average": round(os.getloadavg()[0], 2),
            "max_prediction_ratio": round(max(ratios)[0], 2),
            "max_prediction_screen": max(ratios)[1],
            "screens": len(scores),
            "screen_set": args.screens,
            "themes": list(args.themes) if args.screens == "sim" else [],
            "elements": sum(s.truths for s in scores),
            "stages": configs,
        }
    )
    if not args.json:
        for key, value in result.items():
            print(f"{key:28} {value}")
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
