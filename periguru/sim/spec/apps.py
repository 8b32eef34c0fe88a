"""Where app files live and how to get one by id."""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from ...errors import PeriguruError
from .loader import load_app_file
from .model import AppSpec
from .search_path import SearchPath

BUILTIN_DIR = Path(__file__).parents[1] / "data" / "apps"
APPS_PATH_VARIABLE = "PERIGURU_APPS_PATH"
_search = SearchPath(BUILTIN_DIR, APPS_PATH_VARIABLE)


def add_app_dir(path) -> None:
    """Also look for `<id>.yaml` app files in this folder."""
    _search.add(path)
    _index.cache_clear()


def app_dirs() -> list[Path]:
    return _search.folders()


@lru_cache(maxsize=1)
def _index() -> dict[str, Path]:
    found: dict[str, Path] = {}
    for folder in app_dirs():
        for path in sorted(folder.glob("*.yaml")) if folder.is_dir() else []:
            found.setdefault(path.stem, path)
    return found


def app_ids() -> list[str]:
    return sorted(_index())


@lru_cache(maxsize=64)
def _load(path: str, mtime: float) -> AppSpec:
    return load_app_file(path)


def get_app(app) -> AppSpec:
    """An app by id (from the app folders), by path to a YAML file, or an AppSpec as is."""
    if isinstance(app, AppSpec):
        return app
    if not isinstance(app, (str, os.PathLike)):
        raise PeriguruError(f"an app is an id, a path to an app file or an AppSpec, not {type(app).__name__}")
    text = str(app)
    if text.endswith((".yaml", ".yml")) or os.sep in text:
        path = Path(text)
        if not path.exists():
            raise PeriguruError(f"no app file {path}")
    else:
        path = _index().get(text)
        if path is None:
            known = ", ".join(app_ids()) or "none"
            raise PeriguruError(f"unknown app {text!r}; apps: {known} (app folders: {', '.join(map(str, app_dirs()))})")
    return _load(str(path), path.stat().st_mtime)
