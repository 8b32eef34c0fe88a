"""PeriGuru: a peripheral phone assistant — camera, computer vision, LLM, robot arm."""

from .hookspecs import hookimpl

__all__ = ["hookimpl"]
__version__ = "0.1.0"
