"""Who may print: PeriGuru's own loggers at Hydra's level (INFO), third-party libraries only from
WARNING up, each record once. Ask for more with Hydra's own switch: `hydra.verbose=litellm` (a family
below, or any logger's name), `hydra.verbose=[litellm,httpx]`, or `hydra.verbose=true` for everything."""

from __future__ import annotations

import logging
from collections.abc import Iterable

# A family's name (what the user types after hydra.verbose=) and the loggers its library writes to.
THIRD_PARTY: dict[str, tuple[str, ...]] = {
    "litellm": ("LiteLLM", "LiteLLM Router", "LiteLLM Proxy", "litellm"),
    "httpx": ("httpx", "httpcore"),
    "openai": ("openai",),
    "urllib3": ("urllib3",),
    "onnxruntime": ("onnxruntime",),
    "rapidocr": ("RapidOCR",),
    "matplotlib": ("matplotlib", "PIL"),
}


def hydra_verbose() -> bool | str | list[str]:
    """`hydra.verbose` of the running Hydra job; False outside one."""
    try:
        from hydra.core.hydra_config import HydraConfig
    except ImportError:
        return False
    if not HydraConfig.initialized():
        return False
    verbose = HydraConfig.get().verbose
    return verbose if isinstance(verbose, (bool, str)) else [str(name) for name in verbose]


def asked_for(verbose: bool | str | Iterable[str]) -> set[str] | None:
    """The logger names the user asked to hear (a family stands for all its loggers); None: all of them."""
    if verbose is True:
        return None
    if not verbose:
        return set()
    names = {verbose} if isinstance(verbose, str) else set(verbose)
    wanted = set(names)
    for family, loggers in THIRD_PARTY.items():
        if family in names or names & set(loggers):
            wanted.update(loggers)
    return wanted


def quiet_third_party_loggers(verbose: bool | str | Iterable[str] | None = None) -> None:
    """Third-party loggers at WARNING (a library's stricter level stays) unless asked for, at DEBUG when
    asked; and a library's own console handler goes when the root logger already prints, so that no
    line appears twice. Call it at the start of a run and again right after a library's late import."""
    wanted = asked_for(hydra_verbose() if verbose is None else verbose)
    root_prints = bool(logging.getLogger().handlers)
    for loggers in THIRD_PARTY.values():
        for name in loggers:
            logger = logging.getLogger(name)
            if wanted is None or name in wanted:
                logger.setLevel(logging.DEBUG)
            elif logger.level < logging.WARNING:
                logger.setLevel(logging.WARNING)
            if root_prints and logger.propagate:
                for handler in list(logger.handlers):
                    if isinstance(handler, logging.StreamHandler) and not isinstance(handler, logging.FileHandler):
                        logger.removeHandler(handler)
