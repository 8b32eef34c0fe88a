"""PeriGuru plugin: the `local` LLM backend (llama.cpp, SmolLM2 by default, grammar-constrained)."""

from periguru import hookimpl

from .backend import LocalLlm


@hookimpl
def register_llms(register):
    register("local", LocalLlm)


@hookimpl
def config_search_paths():
    return ["pkg://periguru_llamacpp.conf"]
