"""YOLOv5's loss: each box is given to the anchors whose shape is within 4x of its own, at its grid
cell and the two nearest neighbours; CIoU for the box, BCE for objectness (target: the IoU) and class."""

from __future__ import annotations

import math

import torch
from torch import nn

from .model import STRIDES

ANCHOR_RATIO = 4.0
BALANCE = (4.0, 1.0, 0.4)  # objectness weight of strides 8, 16, 32


def ciou(a: torch.Tensor, b: torch.Tensor, eps: float = 1e-7) -> torch.Tensor:
    """Complete IoU of boxes given as (cx, cy, w, h), row by row."""
    a0, a1 = a[:, :2] - a[:, 2:] / 2, a[:, :2] + a[:, 2:] / 2
    b0, b1 = b[:, :2] - b[:, 2:] / 2, b[:, :2] + b[:, 2:] / 2
    inter = (torch.min(a1, b1) - torch.max(a0, b0)).clamp(0).prod(1)
    union = a[:, 2:].prod(1) + b[:, 2:].prod(1) - inter + eps
    iou = inter / union
    hull = torch.max(a1, b1) - torch.min(a0, b0)
    diagonal = (hull**2).sum(1) + eps
    distance = ((a[:, :2] - b[:, :2]) ** 2).sum(1)
    v = (4 / math.pi**2) * (torch.atan(b[:, 2] / (b[:, 3] + eps)) - torch.atan(a[:, 2] / (a[:, 3] + eps))) ** 2
    with torch.no_grad():
        alpha = v / (v - iou + (1 + eps))
    return iou - (distance / diagonal + v * alpha)


class YoloLoss:
    def __init__(self, anchors: torch.Tensor, classes: int, box: float = 0.05, obj: float = 1.0, cls: float = 0.5):
        self.anchors, self.classes = anchors, classes  # anchors (3, 3, 2) in pixels
        self.weights = (box, obj, cls)
        self.bce = nn.BCEWithLogitsLoss()

    def __call__(self, outputs: list[torch.Tensor], targets: torch.Tensor) -> tuple[torch.Tensor, dict]:
        """`targets` (n, 6): image index, class, cx, cy, w, h in input pixels."""
        box_loss = torch.zeros(())
        obj_loss = torch.zeros(())
        cls_loss = torch.zeros(())
        for level, p in enumerate(outputs):
            stride = STRIDES[level]
            batch, _, h, w, _ = p.shape
            tobj = torch.zeros(p.shape[:4])
            image, anchor, gj, gi, tbox, tcls = self._assigned(targets, level, stride, h, w)
            if len(image):
                pick = p[image, anchor, gj, gi]
                xy = pick[:, :2].sigmoid() * 2 - 0.5
                wh = (pick[:, 2:4].sigmoid() * 2) ** 2 * (self.anchors[level][anchor] / stride)
                iou = ciou(torch.cat((xy, wh), 1), tbox)
                box_loss = box_loss + (1 - iou).mean()
                tobj[image, anchor, gj, gi] = iou.detach().clamp(0).to(tobj.dtype)
                if self.classes > 1:
                    onehot = torch.zeros_like(pick[:, 5:])
                    onehot[torch.arange(len(tcls)), tcls] = 1.0
                    cls_loss = cls_loss + self.bce(pick[:, 5:], onehot)
            obj_loss = obj_loss + self.bce(p[..., 4], tobj) * BALANCE[level]
        box_w, obj_w, cls_w = self.weights
        batch = outputs[0].shape[0]
        parts = {"box": box_loss * box_w, "obj": obj_loss * obj_w, "cls": cls_loss * cls_w}
        return sum(parts.values()) * batch, {k: float(v.detach()) for k, v in parts.items()}

    def _assigned(self, targets, level, stride, h, w):
        """For one level: which prediction learns which box (grid units, offsets within the cell)."""
        anchors = self.anchors[level] / stride  # (3, 2) in cells
        t = targets.clone()
        t[:, 2:] = t[:, 2:] / stride
        n = len(t)
        if n == 0:
            empty = torch.zeros(0, dtype=torch.long)
            return empty, empty, empty, empty, torch.zeros(0, 4), empty
        ratio = t[None, :, 4:6] / anchors[:, None]  # (3, n, 2)
        fits = torch.max(ratio, 1 / ratio).max(2).values < ANCHOR_RATIO  # (3, n)
        anchor_index = torch.arange(3)[:, None].expand(3, n)[fits]
        t = t[None].expand(3, n, 6)[fits]
        centre = t[:, 2:4]
        inverse = torch.tensor([w, h], dtype=centre.dtype) - centre
        g = 0.5
        left, up = ((centre % 1 < g) & (centre > 1)).T
        right, down = ((inverse % 1 < g) & (inverse > 1)).T
        masks = torch.stack((torch.ones_like(left), left, up, right, down))
        offsets = torch.tensor([[0, 0], [1, 0], [0, 1], [-1, 0], [0, -1]], dtype=centre.dtype) * g
        t5 = t[None].expand(5, *t.shape)[masks]
        anchor_index = anchor_index[None].expand(5, -1)[masks]
        shift = (torch.zeros_like(centre)[None] + offsets[:, None])[masks]
        cell = (t5[:, 2:4] - shift).long()
        gi, gj = cell[:, 0].clamp(0, w - 1), cell[:, 1].clamp(0, h - 1)
        tbox = torch.cat((t5[:, 2:4] - torch.stack((gi, gj), 1), t5[:, 4:6]), 1)
        return t5[:, 0].long(), anchor_index, gj, gi, tbox, t5[:, 1].long()
