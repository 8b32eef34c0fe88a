"""A YOLOv5-family detector in plain torch (v6 layout: Conv-BN-SiLU, C3 blocks, SPPF, a PAN neck and
three anchor-based heads at strides 8, 16 and 32), narrow enough to train on two CPU cores.

The exported graph decodes its own output (sigmoid, grid offsets, anchors), so the runtime plugin
needs only onnxruntime, a threshold and NMS."""

from __future__ import annotations

import math

import torch
from torch import nn

STRIDES = (8, 16, 32)


class Conv(nn.Module):
    def __init__(self, c1: int, c2: int, k: int = 1, s: int = 1):
        super().__init__()
        self.conv = nn.Conv2d(c1, c2, k, s, k // 2, bias=False)
        self.bn = nn.BatchNorm2d(c2, eps=1e-3, momentum=0.03)
        self.act = nn.SiLU()

    def forward(self, x):
        return self.act(self.bn(self.conv(x)))


class Bottleneck(nn.Module):
    def __init__(self, c: int, shortcut: bool = True):
        super().__init__()
        self.cv1, self.cv2 = Conv(c, c, 1), Conv(c, c, 3)
        self.add = shortcut

    def forward(self, x):
        y = self.cv2(self.cv1(x))
        return x + y if self.add else y


class C3(nn.Module):
    def __init__(self, c1: int, c2: int, n: int = 1, shortcut: bool = True):
        super().__init__()
        c = c2 // 2
        self.cv1, self.cv2, self.cv3 = Conv(c1, c), Conv(c1, c), Conv(2 * c, c2)
        self.m = nn.Sequential(*(Bottleneck(c, shortcut) for _ in range(n)))

    def forward(self, x):
        return self.cv3(torch.cat((self.m(self.cv1(x)), self.cv2(x)), 1))


class SPPF(nn.Module):
    def __init__(self, c1: int, c2: int, k: int = 5):
        super().__init__()
        c = c1 // 2
        self.cv1, self.cv2 = Conv(c1, c), Conv(4 * c, c2)
        self.m = nn.MaxPool2d(k, 1, k // 2)

    def forward(self, x):
        x = self.cv1(x)
        y1 = self.m(x)
        y2 = self.m(y1)
        return self.cv2(torch.cat((x, y1, y2, self.m(y2)), 1))


class Yolo(nn.Module):
    """`widths`: channels of the stem and the four stages; `anchors`: (3 levels, 3, 2) in pixels."""

    def __init__(self, classes: int, anchors, widths=(8, 16, 32, 64, 128), depth: int = 1):
        super().__init__()
        w0, w1, w2, w3, w4 = widths
        self.classes, self.outputs = classes, classes + 5
        self.stem = Conv(3, w0, 3, 2)
        self.stage1 = nn.Sequential(Conv(w0, w1, 3, 2), C3(w1, w1, depth))
        self.stage2 = nn.Sequential(Conv(w1, w2, 3, 2), C3(w2, w2, 2 * depth))  # P3, /8
        self.stage3 = nn.Sequential(Conv(w2, w3, 3, 2), C3(w3, w3, 2 * depth))  # P4, /16
        self.stage4 = nn.Sequential(Conv(w3, w4, 3, 2), C3(w4, w4, depth), SPPF(w4, w4))  # P5, /32
        self.lateral5, self.top_down4 = Conv(w4, w3), C3(2 * w3, w3, depth, False)
        self.lateral4, self.top_down3 = Conv(w3, w2), C3(2 * w2, w2, depth, False)
        self.down3, self.bottom_up4 = Conv(w2, w2, 3, 2), C3(2 * w2, w3, depth, False)
        self.down4, self.bottom_up5 = Conv(w3, w3, 3, 2), C3(2 * w3, w4, depth, False)
        self.up = nn.Upsample(scale_factor=2, mode="nearest")
        self.register_buffer("anchors", torch.as_tensor(anchors, dtype=torch.float32).view(3, 3, 2))
        self.heads = nn.ModuleList(nn.Conv2d(c, 3 * self.outputs, 1) for c in (w2, w3, w4))
        self.decode = False  # set for export: the graph then returns boxes in input pixels

    def init_biases(self, objects_per_image: float, size: tuple[int, int]) -> None:
        """Priors from YOLOv5: few cells hold an object, classes start evenly likely."""
        cells = size[0] * size[1]
        for head, stride in zip(self.heads, STRIDES):
            b = head.bias.view(3, -1)
            b.data[:, 4] = math.log(objects_per_image / (cells / stride**2) / 3)
            b.data[:, 5:] = math.log(0.6 / max(self.classes - 0.99, 1.0))

    def forward(self, x):
        p3 = self.stage2(self.stage1(self.stem(x)))
        p4 = self.stage3(p3)
        p5 = self.stage4(p4)
        h5 = self.lateral5(p5)
        t4 = self.top_down4(torch.cat((self.up(h5), p4), 1))
        h4 = self.lateral4(t4)
        out3 = self.top_down3(torch.cat((self.up(h4), p3), 1))
        out4 = self.bottom_up4(torch.cat((self.down3(out3), h4), 1))
        out5 = self.bottom_up5(torch.cat((self.down4(out4), h5), 1))
        raw = []
        for head, feature in zip(self.heads, (out3, out4, out5)):
            n, _, h, w = feature.shape
            raw.append(head(feature).view(n, 3, self.outputs, h, w).permute(0, 1, 3, 4, 2).contiguous())
        return self._decoded(raw) if self.decode else raw

    def _decoded(self, raw):
        """(batch, boxes, 5 + classes): centre x, centre y, width, height in input pixels, objectness,
        class scores."""
        out = []
        for level, p in enumerate(raw):
            n, a, h, w, k = p.shape
            stride = STRIDES[level]
            ys, xs = torch.meshgrid(
                torch.arange(h, dtype=torch.float32), torch.arange(w, dtype=torch.float32), indexing="ij"
            )
            grid = torch.stack((xs, ys), -1).view(1, 1, h, w, 2)
            anchor = self.anchors[level].view(1, 3, 1, 1, 2)
            s = p.sigmoid()
            xy = (s[..., :2] * 2 - 0.5 + grid) * stride
            wh = (s[..., 2:4] * 2) ** 2 * anchor
            out.append(torch.cat((xy, wh, s[..., 4:]), -1).view(n, -1, k))
        return torch.cat(out, 1)
