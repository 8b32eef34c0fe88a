"""What the benchmark tests share: run periguru-bench in a subprocess, read its JSON lines."""

import json
import os
import subprocess
import sys


def bench(*args, cwd, timeout=600):
    return subprocess.run(
        [sys.executable, "-m", "periguru.bench.cli", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=dict(os.environ),
    )


def lines(path):
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
