"""Backend `replay`: answers only from the reply cache, never calls a model, fails clearly on a miss."""

from __future__ import annotations

from .. import hookimpl
from ..errors import PeriguruError
from ..stages import Prompt, Reply
from .reply_cache import ReplyCache, recorded_pairs, resolve_cache_dir


class ReplayMiss(PeriguruError):
    """The cache holds no reply for this prompt."""


class ReplayLlm:
    """Replays the replies that `backend`/`model` gave to exactly the same prompts and images.
    With no `backend`, the cache folder must hold the replies of exactly one backend and model."""

    def __init__(self, cache_dir: str = "", backend: str = "", model: str = ""):
        root = resolve_cache_dir(cache_dir)
        pairs = recorded_pairs(root)
        if not pairs:
            raise PeriguruError(
                f"replay: the reply cache {root} holds no replies; run the benchmark once with "
                f"a real backend (its replies are cached there), or point llm.cache_dir at "
                f"the folder that holds them"
            )
        if not backend:
            if len(pairs) > 1:
                listing = ", ".join(f"{b}/{m}" for b, m in pairs)
                raise PeriguruError(
                    f"replay: {root} holds replies of several backends ({listing}); say which "
                    f"with llm.backend=NAME llm.model=MODEL"
                )
            backend, recorded = pairs[0]
            model = model or recorded
        self.cache = ReplyCache(root, backend, model or backend)
        if (backend, self.cache.model) not in pairs:
            listing = ", ".join(f"{b}/{m}" for b, m in pairs)
            raise PeriguruError(f"replay: {root} holds no replies of {backend}/{self.cache.model}; it holds {listing}")

    def decide(self, prompt: Prompt) -> Reply:
        key = self.cache.key(prompt)
        reply = self.cache.get(key)
        if reply is None:
            raise ReplayMiss(
                f"replay: no cached reply of {self.cache.backend}/{self.cache.model} for this prompt "
                f"(task {prompt.task!r}, key {key[:12]}, looked in {self.cache.path(key)}). The prompt or "
                f"screenshot differs from the recorded run: use the same perception, formatter and task "
                f"settings as when it was recorded, or record again with the real backend"
            )
        return reply


@hookimpl
def register_llms(register):
    register("replay", ReplayLlm)
