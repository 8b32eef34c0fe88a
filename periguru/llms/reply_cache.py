"""Every reply on disk, under a hash of (backend, model, prompt text, image bytes), so that a
benchmark can be rerun for free and exactly (`replay` reads only this cache).

    llm = cached(llm, cache_dir, backend="litellm", model="gpt-4o")

Layout: `<cache_dir>/<backend>/<model>/<key[:2]>/<key>.json`, one small JSON file per reply,
written atomically, so that parallel sweep jobs can share one cache folder.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import tempfile
from pathlib import Path

import numpy as np

from ..episode import Usage
from ..errors import PeriguruError
from ..stages import Prompt, Reply, StatefulLlm

CACHE_DIR_VARIABLE = "PERIGURU_REPLY_CACHE"


def default_cache_dir() -> Path:
    """$PERIGURU_REPLY_CACHE, else $XDG_CACHE_HOME/periguru/replies (~/.cache/periguru/replies)."""
    if os.environ.get(CACHE_DIR_VARIABLE):
        return Path(os.environ[CACHE_DIR_VARIABLE]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "periguru" / "replies"


def resolve_cache_dir(cache_dir: str | os.PathLike | None) -> Path:
    return Path(cache_dir).expanduser() if cache_dir else default_cache_dir()


def model_folder(model: str) -> str:
    """A model name as one folder name: `openai/gpt-4o` -> `openai--gpt-4o`."""
    slug = re.sub(r"[^A-Za-z0-9._-]+", "-", model.replace("/", "--")).strip("-")
    return slug or "default"


def reply_key(backend: str, model: str, prompt: Prompt) -> str:
    digest = hashlib.sha256()
    header = json.dumps([backend, model, prompt.system, prompt.text], ensure_ascii=False)
    digest.update(header.encode("utf-8"))
    if prompt.image is not None:
        image = np.ascontiguousarray(prompt.image)
        digest.update(f"|image {image.dtype.str} {image.shape}|".encode("ascii"))
        digest.update(image.tobytes())
    return digest.hexdigest()


class ReplyCache:
    """The replies of one (backend, model) pair."""

    def __init__(self, cache_dir: str | os.PathLike | None, backend: str, model: str):
        if not backend:
            raise PeriguruError("the reply cache needs the name of the backend whose replies it keeps")
        self.root = resolve_cache_dir(cache_dir)
        self.backend = backend
        self.model = model or backend
        self.folder = self.root / backend / model_folder(self.model)

    def path(self, key: str) -> Path:
        return self.folder / key[:2] / f"{key}.json"

    def key(self, prompt: Prompt) -> str:
        return reply_key(self.backend, self.model, prompt)

    def get(self, key: str) -> Reply | None:
        path = self.path(key)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            return None
        except (OSError, json.JSONDecodeError) as error:
            raise PeriguruError(
                f"the cached reply {path} cannot be read ({error}); delete it to record it again"
            ) from None
        return Reply(
            text=data["text"],
            usage=Usage.from_dict(data.get("usage", {})),
            backend=data.get("reply_backend", self.backend),
            cached=True,
        )

    def put(self, key: str, prompt: Prompt, reply: Reply) -> Path:
        path = self.path(key)
        path.parent.mkdir(parents=True, exist_ok=True)
        data = {
            "key": key,
            "backend": self.backend,
            "model": self.model,
            "task": prompt.task,
            "text": reply.text,
            "usage": reply.usage.to_dict(),
            "reply_backend": reply.backend,
        }
        handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=".", suffix=".tmp")
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            json.dump(data, stream, ensure_ascii=False, indent=1)
        os.replace(temporary, path)
        return path

    def __len__(self) -> int:
        return sum(1 for _ in self.folder.glob("*/*.json")) if self.folder.is_dir() else 0


class CachedLlm:
    """Answers from the cache when it can, else asks the wrapped backend and stores its reply."""

    def __init__(self, llm, cache: ReplyCache):
        self.llm = llm
        self.cache = cache
        self.hits = 0
        self.misses = 0

    def decide(self, prompt: Prompt) -> Reply:
        key = self.cache.key(prompt)
        reply = self.cache.get(key)
        if reply is not None:
            self.hits += 1
            return reply
        self.misses += 1
        reply = self.llm.decide(prompt)
        self.cache.put(key, prompt, reply)
        return reply

    def __getattr__(self, name):
        return getattr(self.llm, name)


def cached(llm, cache_dir: str | os.PathLike | None, backend: str, model: str = ""):
    """Wrap `llm` so that every reply is stored (and reused) under (backend, model, prompt, image).
    A replay backend, which already reads the cache, is returned as it is, and so is a backend that
    remembers its own decisions (`StatefulLlm`): a reply from disk would skip its memory."""
    from .replay import ReplayLlm

    if isinstance(llm, (ReplayLlm, CachedLlm, StatefulLlm)):
        return llm
    return CachedLlm(llm, ReplyCache(cache_dir, backend, model))


def cache_identity(llm_config) -> tuple[str, str]:
    """(backend, model) for a backend's config node: its `name`, and its `model` when it has one."""
    backend = str(llm_config["name"])
    model = str(llm_config.get("model") or "") if hasattr(llm_config, "get") else ""
    return backend, model or backend


def recorded_pairs(cache_dir: str | os.PathLike | None) -> list[tuple[str, str]]:
    """The (backend, model) pairs that have replies under `cache_dir`."""
    root = resolve_cache_dir(cache_dir)
    if not root.is_dir():
        return []
    pairs = []
    for backend in sorted(p for p in root.iterdir() if p.is_dir()):
        for folder in sorted(p for p in backend.iterdir() if p.is_dir()):
            sample = next(folder.glob("*/*.json"), None)
            if sample is not None:
                try:
                    model = json.loads(sample.read_text(encoding="utf-8")).get("model") or folder.name
                except (OSError, json.JSONDecodeError):
                    model = folder.name
                pairs.append((backend.name, model))
    return pairs
