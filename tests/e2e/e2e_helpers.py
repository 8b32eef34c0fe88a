"""Running the real `periguru` command and reading what it wrote."""

import json
import os
import subprocess
import sys
from pathlib import Path


def run_periguru(*args, cwd, timeout=300, env=None, module="periguru.cli"):
    environment = dict(os.environ, **(env or {}))
    return subprocess.run(
        [sys.executable, "-m", module, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, env=environment
    )


def read_steps(folder: Path) -> list[dict]:
    return [json.loads(line) for line in (folder / "steps.jsonl").read_text().splitlines() if line.strip()]
