"""PeriGuru plugin: the `litellm` LLM backend (any provider litellm knows, or a local server).

litellm itself is imported only when the backend answers its first prompt."""

from periguru import hookimpl

from .backend import LitellmLlm


@hookimpl
def register_llms(register):
    register("litellm", LitellmLlm)


@hookimpl
def config_search_paths():
    return ["pkg://periguru_litellm.conf"]
