"""HTML pages people look at: one per episode (every step's picture, prompt, reply, feedback) and an
index per benchmark run."""

from __future__ import annotations

from html import escape
from pathlib import Path

from ..actions import format_action
from ..recorder import camera_file, load_episode

STYLE = """
body{font-family:system-ui,Roboto,sans-serif;margin:24px;color:#1d1d1f;background:#fafafa}
h1{font-size:22px;margin:0 0 4px} .sub{color:#555;margin-bottom:18px}
.ok{color:#1a7f37;font-weight:600} .bad{color:#c62828;font-weight:600}
.step{display:flex;gap:20px;background:#fff;border:1px solid #ddd;border-radius:10px;padding:14px;margin:14px 0}
.step img{width:300px;border:1px solid #ccc;border-radius:8px} .step img.camera{width:420px;align-self:flex-start}
figure{margin:0} figcaption{color:#666;font-size:12px;text-align:center} video{max-width:100%;border-radius:8px}
.step .text{flex:1;min-width:0} pre{white-space:pre-wrap;background:#f3f3f3;padding:8px;border-radius:6px;font-size:12px;max-height:360px;overflow:auto}
table{border-collapse:collapse;background:#fff} td,th{border:1px solid #ddd;padding:5px 9px;font-size:14px;text-align:left}
th{background:#f0f0f0} .call{font-family:monospace;font-size:15px;background:#eef4ff;padding:2px 6px;border-radius:4px}
"""


def _page(title: str, body: str) -> str:
    return (
        f"<!doctype html><html><head><meta charset='utf-8'><title>{escape(title)}</title>"
        f"<style>{STYLE}</style></head><body>{body}</body></html>"
    )


def _verdict(success) -> str:
    if success is None:
        return "<span>not checked</span>"
    return "<span class='ok'>✓ success</span>" if success else "<span class='bad'>✗ failure</span>"


def write_episode_report(folder: Path) -> Path | None:
    folder = Path(folder)
    if not (folder / "episode.json").exists():
        return None
    episode = load_episode(folder)
    parts = [
        f"<h1>{escape(episode.task)}</h1>",
        f"<div class='sub'>{escape(episode.task_id)} · app {escape(episode.app)} · "
        f"{_verdict(episode.success)} · {escape(episode.result)}: {escape(episode.reason)} · "
        f"{len(episode.steps)} steps</div>",
    ]
    if (folder / "episode.mp4").exists():
        parts.append("<video controls muted src='episode.mp4'></video>")
    for step in episode.steps:
        call = format_action(step.action) if step.action is not None else "(no valid function call)"
        mark = "ok" if step.outcome.ok else "bad"
        took = ", ".join(f"{k} {v:.0f} ms" for k, v in step.timings.items() if "." not in k)
        picture = f"<img src='{escape(step.screenshot)}' alt='step {step.index + 1}'>" if step.screenshot else ""
        if (folder / camera_file(step.index)).exists():  # a camera saw the phone: its frame beside the screen
            picture = (
                f"<figure><img class='camera' src='{camera_file(step.index)}' alt='camera, step "
                f"{step.index + 1}'><figcaption>camera</figcaption></figure>"
                f"<figure>{picture}<figcaption>rectified screen</figcaption></figure>"
            )
        parts.append(
            f"<div class='step'>{picture}<div class='text'>"
            f"<h3>Step {step.index + 1}: <span class='call'>{escape(call)}</span></h3>"
            f"<p class='{mark}'>{escape(step.outcome.feedback or ('done' if step.outcome.ok else 'failed'))}</p>"
            f"<p>Reply:</p><pre>{escape(step.reply)}</pre>"
            f"<details><summary>Prompt ({len(step.prompt)} characters)</summary><pre>{escape(step.prompt)}</pre></details>"
            f"<p style='color:#666;font-size:13px'>{escape(took)}</p></div></div>"
        )
    path = folder / "report.html"
    path.write_text(_page(episode.task, "".join(parts)))
    return path


def _rate(value) -> str:
    return "—" if value is None else f"{value:.3f}"


def write_index(folder: Path, results, summary: dict) -> Path:
    folder = Path(folder)
    config = summary.get("config", {})
    routes = summary.get("routes", ["plan"])
    rows = []
    for r in sorted(results, key=lambda r: (r.suite, r.task_id, routes.index(r.route) if r.route in routes else 9)):
        link = Path(r.episode_dir).relative_to(folder) / "report.html" if r.episode_dir else ""
        rows.append(
            f"<tr><td><a href='{escape(str(link))}'>{escape(r.task_id)}</a></td><td>{escape(r.suite)}</td>"
            f"<td>{escape(r.route)}</td><td>{_verdict(r.success)}</td><td>{r.steps} / {r.optimal_steps}</td>"
            f"<td>{escape(r.result)}</td><td>{escape(r.reason[:120])}</td><td>{r.wall_s:.1f}</td></tr>"
        )
    rates = []
    for key, name, route in (("plan", "Plan SR", "plan"), ("exec", "Execution SR", "execution")):
        if route not in routes:
            continue
        rates.append(
            f"{name} "
            + " · ".join(
                f"{split} {_rate(summary.get(f'{key}_sr_{split}', summary.get(f'sr_{split}')))}"
                for split in ("multi", "single", "generated")
            )
        )
    if "execution" not in routes:
        rates.append("Execution SR not run (no rig: add +rig=mujoco)")
    rates = " · ".join(rates)
    lost = summary.get("lost_in_execution")
    head = (
        f"<h1>Benchmark: {escape(' · '.join(f'{k}={v}' for k, v in config.items()))}</h1>"
        f"<div class='sub'>{escape(rates)} · average steps (successful multi) "
        f"{_rate(summary.get('avg_steps_multi'))} · {summary.get('tasks', 0)} tasks"
        + (f" · planned right but failed on the rig: {escape(', '.join(lost))}" if lost else "")
        + "</div>"
    )
    table = (
        "<table><tr><th>task</th><th>suite</th><th>route</th><th>result</th><th>steps / optimal</th><th>end</th>"
        "<th>reason</th><th>s</th></tr>" + "".join(rows) + "</table>"
    )
    path = folder / "index.html"
    path.write_text(_page("PeriGuru benchmark", head + table))
    return path
