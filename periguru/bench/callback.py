"""A Hydra callback: when a sweep ends, one table, plots and an index over all its jobs."""

from __future__ import annotations

from pathlib import Path

from hydra.experimental.callback import Callback


class SweepReport(Callback):
    def on_multirun_end(self, config, **kwargs) -> None:
        from .report import write_sweep_report

        sweep_dir = Path(config.hydra.sweep.dir)
        if not sweep_dir.exists():
            return
        table = write_sweep_report(sweep_dir)
        print(f"\n{table.read_text()}\nSweep report: {sweep_dir / 'index.html'}", flush=True)
