"""PeriGuru plugin: the `litellm` LLM backend (any provider litellm knows, or a local server) and
the `vlm` icon labeller (a multimodal model names the icons).

litellm itself is imported only when the backend answers its first prompt."""

from periguru import hookimpl

from .backend import LitellmLlm
from .vlm_icons import VlmIconLabeller


@hookimpl
def register_llms(register):
    register("litellm", LitellmLlm)


@hookimpl
def register_icon_labellers(register):
    register("vlm", VlmIconLabeller)


@hookimpl
def config_search_paths():
    return ["pkg://periguru_litellm.conf"]
