"""Pictures of a sweep: success rate per configuration (as the paper's Fig. 5) and latency per stage."""

from __future__ import annotations

from pathlib import Path

ABLATION_KEYS = ("detector", "lists", "order", "example", "feedback")


def _labels(rows: list[dict]) -> list[str]:
    """Prompt, model and image on one line; below, only the settings that differ between rows."""
    varying = [k for k in ABLATION_KEYS if len({row.get(k) for row in rows}) > 1]
    labels = []
    for row in rows:
        lines = [f"{row['prompt']} · {row['llm']}", "image" if row["image"] == "yes" else "no image"]
        lines += [f"{k}={row[k]}" for k in varying]
        labels.append("\n".join(lines))
    return labels


def plot_success(rows: list[dict], path: Path) -> Path | None:
    if not rows:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    splits = [("plan_sr_multi", "multi-step"), ("plan_sr_single", "single-step"), ("plan_sr_generated", "generated")]
    if any(row.get("exec_sr_multi") is not None or row.get("exec_sr_single") is not None for row in rows):
        splits += [("exec_sr_multi", "multi-step, rig"), ("exec_sr_single", "single-step, rig")]
    x = np.arange(len(rows))
    width = 0.8 / len(splits)
    figure, axis = plt.subplots(figsize=(max(6, 1.9 * len(rows) + 2), 4.6))
    for i, (key, name) in enumerate(splits):
        values = [row[key] if row[key] is not None else 0 for row in rows]
        bars = axis.bar(
            x + (i - (len(splits) - 1) / 2) * width,
            values,
            width,
            label=name,
            hatch="//" if key.startswith("exec") else None,
        )
        axis.bar_label(
            bars,
            labels=[f"{v:.2f}" if row[key] is not None else "" for v, row in zip(values, rows)],
            fontsize=7,
            padding=2,
        )
    axis.set_xticks(x, _labels(rows), fontsize=7)
    axis.set_ylim(0, 1.08)
    axis.set_ylabel("success rate (Plan SR; hatched: Execution SR)")
    axis.set_title("Success rate per configuration")
    axis.legend(fontsize=8, loc="upper left")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def plot_latency(summaries: list[tuple[Path, dict]], rows: list[dict], path: Path) -> Path | None:
    if not summaries:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stages = sorted(
        {
            k
            for _, s in summaries
            for k in s.get("stage_ms_p50", {})
            if "." in k or k in ("camera", "formatter", "llm", "actuator", "retriever")
        }
    )
    stages = [s for s in stages if s != "perception"]
    figure, axis = plt.subplots(figsize=(max(6, 1.9 * len(rows) + 2), 4.6))
    bottoms = [0.0] * len(summaries)
    for stage in stages:
        values = [s.get("stage_ms_p50", {}).get(stage, 0.0) for _, s in summaries]
        axis.bar(range(len(summaries)), values, bottom=bottoms, label=stage.replace("perception.", ""))
        bottoms = [b + v for b, v in zip(bottoms, values)]
    axis.set_xticks(range(len(rows)), _labels(rows), fontsize=7)
    axis.set_ylabel("median ms per step")
    axis.set_title("Latency per stage")
    axis.legend(fontsize=7, ncol=2)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path
