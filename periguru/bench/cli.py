"""`periguru-bench`: the task suites under a configuration (a Hydra app over the same conf/)."""

from __future__ import annotations

import json
from pathlib import Path

from ..cli import fail, run_hydra_app
from ..errors import PeriguruError


def run(cfg) -> dict:
    from hydra.core.hydra_config import HydraConfig

    from .report import write_sweep_report
    from .runner import run_benchmark

    out_dir = Path(HydraConfig.get().runtime.output_dir)
    try:
        summary = run_benchmark(cfg, out_dir, progress=bool(cfg.bench.progress))
    except PeriguruError as error:
        fail(str(error))
    table = write_sweep_report(out_dir)
    print(table.read_text(), flush=True)
    print(f"Wall time {summary['wall_s_this_run']:.1f} s for this run; report: {out_dir / 'index.html'}")
    print(json.dumps({k: v for k, v in summary.items() if k != "stage_ms_p50"}), flush=True)
    return summary


def main() -> None:
    run_hydra_app("bench", run)


if __name__ == "__main__":
    main()
