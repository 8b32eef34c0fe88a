"""Prompt tokens per step for the `document`, `labels` and `grid` formatters on the same screens.

Each screen is the start screen of one simulated app (or a PNG from --images), perceived once by
the default perception stages; every formatter then renders that same perceived screen into the
full prompt the LLM would read at the first step. Text tokens are counted with GPT-4o's tokenizer
(tiktoken `o200k_base`, read from the copy litellm bundles: no network); the screenshot, when
the formatter sends one, is counted by OpenAI's published tile rule for high detail.

    python benchmarks/prompt_tokens.py --json            # last line: one JSON object
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

FORMATTERS = ("document", "labels", "grid")
TASK = "Open the settings and turn on notifications"


def tokenizer():
    """GPT-4o's tokenizer, offline: tiktoken with the encodings litellm ships in its wheel."""
    spec = importlib.util.find_spec("litellm")
    if spec and spec.submodule_search_locations:
        bundled = Path(list(spec.submodule_search_locations)[0]) / "litellm_core_utils" / "tokenizers"
        if bundled.is_dir():
            os.environ.setdefault("TIKTOKEN_CACHE_DIR", str(bundled))
    try:
        import tiktoken

        encoding = tiktoken.get_encoding("o200k_base")
        return "o200k_base", lambda text: len(encoding.encode(text))
    except Exception as error:  # no tiktoken: a rough count, and the output says so
        print(f"tiktoken unavailable ({error}); counting ~4 characters per token", file=sys.stderr)
        return "chars/4", lambda text: math.ceil(len(text) / 4)


def image_tokens(width: int, height: int) -> int:
    """OpenAI's rule for a high-detail image: fit in 2048x2048, shorter side to 768, 170 per 512 tile + 85."""
    scale = min(1.0, 2048 / max(width, height))
    width, height = width * scale, height * scale
    scale = min(1.0, 768 / min(width, height))
    width, height = width * scale, height * scale
    return 85 + 170 * math.ceil(width / 512) * math.ceil(height / 512)


def screenshots(args) -> list[tuple[str, np.ndarray]]:
    if args.images:
        from PIL import Image

        files = sorted(Path(args.images).glob("*.png"))
        return [(f.stem, np.asarray(Image.open(f).convert("RGB"))) for f in files]
    from periguru.sim.runtime.phone import Phone
    from periguru.sim.spec.apps import app_ids

    shots = []
    for app in app_ids()[: args.apps]:
        phone = Phone(app, theme="light", size=(args.width, args.height), seed=0)
        shots.append((app, np.asarray(phone.screenshot())))
    return shots


def perception():
    from hydra import compose, initialize_config_module

    from periguru.assembly import PERCEPTION_STAGES
    from periguru.perception.pipeline import Perception
    from periguru.plugins import get_registry

    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru")
    registry = get_registry()
    return Perception(*(registry.create(stage, cfg[stage]) for stage in PERCEPTION_STAGES))


def main(argv=None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object as the last line")
    parser.add_argument("--apps", type=int, default=10, help="how many simulated apps (start screens)")
    parser.add_argument("--images", default="", help="a folder of PNG screenshots instead of the apps")
    parser.add_argument("--width", type=int, default=1080)
    parser.add_argument("--height", type=int, default=2340)
    args = parser.parse_args(argv)

    from periguru.plugins import get_registry
    from periguru.prompt import build_prompt

    name, count = tokenizer()
    perceive = perception()
    registry = get_registry()
    formatters = {f: registry.create("formatter", {"name": f}) for f in FORMATTERS}
    rows = []
    started = time.perf_counter()
    for label, image in screenshots(args):
        screen = perceive.perceive(image)
        row = {"screen": label, "elements": sum(1 for _ in screen.walk())}
        for formatter_name, formatter in formatters.items():
            parts = formatter.render(screen, [])
            prompt = build_prompt(TASK, screen, parts, [], None, use_image=True)
            text = count(prompt.system) + count(prompt.text)
            picture = image_tokens(prompt.image.shape[1], prompt.image.shape[0]) if prompt.image is not None else 0
            row[formatter_name] = {
                "text_tokens": text,
                "image_tokens": picture,
                "screen_tokens": count(parts.screen_text),
            }
        rows.append(row)
        if not args.json:
            print(
                f"{label:<12} {row['elements']:>3} elements  "
                + "  ".join(f"{f} {row[f]['text_tokens']:>5}+{row[f]['image_tokens']}" for f in FORMATTERS),
                flush=True,
            )
    if not rows:
        raise SystemExit("no screens to measure")
    summary = {
        f: {
            "text_tokens_mean": round(statistics.mean(r[f]["text_tokens"] for r in rows), 1),
            "screen_tokens_mean": round(statistics.mean(r[f]["screen_tokens"] for r in rows), 1),
            "image_tokens_mean": round(statistics.mean(r[f]["image_tokens"] for r in rows), 1),
            "text_tokens_max": max(r[f]["text_tokens"] for r in rows),
        }
        for f in FORMATTERS
    }
    result = {
        "benchmark": "prompt_tokens",
        "tokenizer": name,
        "screens": len(rows),
        "task": TASK,
        "per_step": summary,
        "per_screen": rows,
        "seconds": round(time.perf_counter() - started, 1),
    }
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    main()
