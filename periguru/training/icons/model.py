"""A small CNN for 32x32 glyph maps: four stages of 3x3 convolutions (BatchNorm, ReLU), max-pooled
between them, global average pooling and one linear layer."""

from __future__ import annotations

import torch
from torch import nn


def _conv(c_in: int, c_out: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(c_in, c_out, 3, padding=1, bias=False), nn.BatchNorm2d(c_out), nn.ReLU(inplace=True))


class IconNet(nn.Module):
    def __init__(self, classes: int, widths=(16, 32, 48, 64)):
        super().__init__()
        w1, w2, w3, w4 = widths
        self.features = nn.Sequential(
            _conv(1, w1),
            nn.MaxPool2d(2),
            _conv(w1, w2),
            _conv(w2, w2),
            nn.MaxPool2d(2),
            _conv(w2, w3),
            _conv(w3, w3),
            nn.MaxPool2d(2),
            _conv(w3, w4),
            nn.AdaptiveAvgPool2d(1),
            nn.Flatten(),
        )
        self.head = nn.Sequential(nn.Dropout(0.2), nn.Linear(w4, classes))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(batch, 1, side, side) in [0, 1] -> class logits."""
        return self.head(self.features(x))
