"""The results table of a sweep: one row per configuration, the paper's numbers beside ours."""

from __future__ import annotations

import csv
import json
from pathlib import Path

from .paper import PAPER_TABLE1, paper_row

COLUMNS = [
    "framework",
    "prompt",
    "llm",
    "image",
    "detector",
    "lists",
    "order",
    "example",
    "feedback",
    "plan_sr_multi",
    "plan_sr_single",
    "plan_sr_generated",
    "exec_sr_multi",
    "exec_sr_single",
    "exec_sr_generated",
    "avg_steps",
    "tasks",
    "paper_plan_sr_multi",
    "paper_plan_sr_single",
    "paper_plan_sr_rico",
    "paper_exec_sr_multi",
    "paper_exec_sr_single",
    "paper_avg_steps",
    "folder",
]


def load_summaries(sweep_dir: Path) -> list[tuple[Path, dict]]:
    found = []
    for path in sorted(Path(sweep_dir).rglob("summary.json")):
        try:
            found.append((path.parent, json.loads(path.read_text())))
        except json.JSONDecodeError:
            continue
    return found


def _fmt(value, digits=3):
    if value is None:
        return "—"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def _rates(summary: dict) -> dict:
    """Plan and Execution SR per split; a summary written before routes existed holds one route's
    `sr_*`, whose kind its `mode` says."""
    splits = ("multi", "single", "generated")
    if any(f"plan_sr_{split}" in summary for split in splits):
        return {
            f"{kind}_sr_{split}": summary.get(f"{kind}_sr_{split}") for kind in ("plan", "exec") for split in splits
        }
    kind = "plan" if summary.get("config", {}).get("mode", "plan") == "plan" else "exec"
    rates = {f"{k}_sr_{split}": None for k in ("plan", "exec") for split in splits}
    rates.update({f"{kind}_sr_{split}": summary.get(f"sr_{split}") for split in splits})
    return rates


def row_of(folder: Path, summary: dict, root: Path) -> dict:
    config = summary.get("config", {})
    paper = paper_row(config.get("formatter", ""), config.get("model", ""), bool(config.get("image")))
    return {
        "framework": "AppAgent-style" if config.get("formatter") == "grid" else "PeriGuru",
        "prompt": config.get("formatter", ""),
        "llm": config.get("model", config.get("llm", "")),
        "image": "yes" if config.get("image") else "no",
        "detector": config.get("detector", ""),
        "lists": config.get("clusterer", ""),
        "order": config.get("sorter", ""),
        "example": config.get("retriever", ""),
        "feedback": "yes" if config.get("feedback", True) else "no",
        **_rates(summary),
        "avg_steps": summary.get("avg_steps_multi"),
        "tasks": summary.get("tasks", 0),
        "paper_plan_sr_multi": paper[4] if paper else None,
        "paper_plan_sr_single": paper[5] if paper else None,
        "paper_plan_sr_rico": paper[6] if paper else None,
        "paper_exec_sr_multi": paper[7] if paper else None,
        "paper_exec_sr_single": paper[8] if paper else None,
        "paper_avg_steps": paper[9] if paper else None,
        "folder": str(folder.relative_to(root)) if folder != root else ".",
    }


def write_table(sweep_dir: Path) -> tuple[Path, Path, list[dict]]:
    root = Path(sweep_dir)
    rows = [row_of(folder, summary, root) for folder, summary in load_summaries(root)]
    csv_path, md_path = root / "results.csv", root / "results.md"
    with csv_path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: "" if v is None else v for k, v in row.items()})
    shown = [c for c in COLUMNS if c != "folder"]
    lines = ["| " + " | ".join(shown) + " |", "|" + "---|" * len(shown)]
    for row in rows:
        cells = [_fmt(row[c], 2 if c.endswith("steps") else 3) for c in shown]
        cells = ["not run" if c.startswith("exec") and row[c] is None else v for c, v in zip(shown, cells)]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("The paper's Table I, for comparison (their 10 apps and tasks, a real arm for Execution SR):")
    lines.append("")
    lines.append(
        "| framework | prompt | llm | image | plan_sr_multi | plan_sr_single | plan_sr_rico | "
        "exec_sr_multi | exec_sr_single | avg_steps |"
    )
    lines.append("|" + "---|" * 10)
    for row in PAPER_TABLE1:
        lines.append(
            "| "
            + " | ".join(
                [row[0], row[1], row[2], "yes" if row[3] else "no"]
                + [_fmt(v, 2 if i == 5 else 3) for i, v in enumerate(row[4:])]
            )
            + " |"
        )
    lines.append("")
    lines.append(
        "Plan SR: the planned actions executed in software on the nearest interactive element of the "
        "simulated phone (camera `screenshot`, actuator `direct`). Execution SR: the same tasks through "
        "the rig (`+rig=mujoco`: the camera sees the phone, the arm's stylus touches it); a run with a "
        'rig measures both, a run without says "not run". Average steps: successful multi-step '
        "tasks, through the rig when there is one. Paper columns: PeriGuru paper, Table I (their apps "
        "and tasks, a real arm, not ours)."
    )
    md_path.write_text("\n".join(lines) + "\n")
    return md_path, csv_path, rows
