"""An exponential moving average of the weights (YOLOv5's ModelEMA): steadier than the last step."""

from __future__ import annotations

import copy
import math

import torch


class ModelEma:
    def __init__(self, model: torch.nn.Module, decay: float = 0.9999, tau: float = 2000):
        self.model = copy.deepcopy(model).eval()
        self.updates, self.decay, self.tau = 0, decay, tau
        for p in self.model.parameters():
            p.requires_grad_(False)

    def update(self, model: torch.nn.Module) -> None:
        self.updates += 1
        d = self.decay * (1 - math.exp(-self.updates / self.tau))
        with torch.no_grad():
            source = model.state_dict()
            for name, value in self.model.state_dict().items():
                if value.dtype.is_floating_point:
                    value.mul_(d).add_(source[name].detach(), alpha=1 - d)
                else:
                    value.copy_(source[name])
