"""Everything a finished sweep leaves for people: results.md/.csv, two plots, an index page."""

from __future__ import annotations

from html import escape
from pathlib import Path

from .html_report import _page, _rate
from .plots import plot_latency, plot_success
from .table import load_summaries, write_table


def _exec(value) -> str:
    return "not run" if value is None else _rate(value)


def write_sweep_report(sweep_dir: Path) -> Path:
    root = Path(sweep_dir)
    md_path, _, rows = write_table(root)
    summaries = load_summaries(root)
    plot_success(rows, root / "success_rate.png")
    plot_latency(summaries, rows, root / "latency.png")
    items = "".join(
        f"<tr><td><a href='{escape(r['folder'])}/index.html'>{escape(r['prompt'])} · {escape(r['llm'])} · "
        f"image {r['image']}</a></td><td>{escape(r['detector'])} / {escape(r['lists'])} / {escape(r['order'])} / "
        f"{escape(r['example'])} / feedback {r['feedback']}</td><td>{_rate(r['plan_sr_multi'])}</td>"
        f"<td>{_rate(r['plan_sr_single'])}</td><td>{_rate(r['plan_sr_generated'])}</td>"
        f"<td>{_exec(r['exec_sr_multi'])}</td><td>{_exec(r['exec_sr_single'])}</td>"
        f"<td>{_rate(r['avg_steps'])}</td><td>{_rate(r['paper_plan_sr_multi'])}</td>"
        f"<td>{_rate(r['paper_exec_sr_multi'])}</td></tr>"
        for r in rows
    )
    body = (
        "<h1>PeriGuru sweep</h1><div class='sub'>Plan SR (software touches) and Execution SR (through the "
        "rig, with +rig=mujoco) on the simulated phone; the paper's Table I beside (their tasks, not ours)."
        "</div><table><tr><th>configuration</th>"
        "<th>detector / lists / order / example / feedback</th><th>plan multi</th><th>plan single</th>"
        "<th>plan generated</th><th>exec multi</th><th>exec single</th><th>avg steps</th>"
        "<th>paper plan multi</th><th>paper exec multi</th></tr>" + items + "</table>"
        "<p><img src='success_rate.png' style='max-width:100%'></p>"
        "<p><img src='latency.png' style='max-width:100%'></p>"
    )
    if not (root / "summary.json").exists():  # one run's own index (every task, both routes) stays
        (root / "index.html").write_text(_page("PeriGuru sweep", body))
    return md_path
