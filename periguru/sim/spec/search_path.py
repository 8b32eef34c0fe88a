"""Where the phone looks for files of one kind (apps, tasks): its built-in folder, folders added at
run time, then the folders an environment variable lists."""

from __future__ import annotations

import os
from pathlib import Path


class SearchPath:
    def __init__(self, builtin: Path, variable: str):
        self.builtin, self.variable = builtin, variable
        self.added: list[Path] = []

    def add(self, path) -> None:
        path = Path(path)
        if path not in self.added:
            self.added.append(path)

    def folders(self) -> list[Path]:
        env = [Path(p) for p in os.environ.get(self.variable, "").split(os.pathsep) if p]
        return [self.builtin, *self.added, *env]
