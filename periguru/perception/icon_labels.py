"""Icon labeller `none`: leaves every icon unlabelled (the learned labeller is a separate plugin)."""

from __future__ import annotations

import numpy as np

from .. import hookimpl
from ..elements import Element


class NoIconLabeller:
    def label(self, image: np.ndarray, elements: list[Element]) -> list[Element]:
        return elements


@hookimpl
def register_icon_labellers(register):
    register("none", NoIconLabeller)
