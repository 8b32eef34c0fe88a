"""Gradient binarisation: a pixel is an edge where any colour channel jumps to its neighbour.

A camera's picture of a screen (rectified) is told from a screenshot, its edges steepened and its
sensor grain flattened first: the lens's blur halves a faint outline's step (a card on the page) and
merges what lies close, and the grain shades every flat surface by a level or two, which would make
a button's plain face read as a picture's shading."""

from __future__ import annotations

import cv2
import numpy as np

GRAIN_QUANTUM = 5  # grey levels a camera frame's flat surfaces are rounded to (its grain is 1-3 after the rectifier)
QUIET_STEP = 6  # grey levels: a pixel stepping this much is by an edge; grain and shading step less
GRAIN_TILE = 24  # work px: the tiles grain is looked for in (about 4% of the width)
GRAIN_PIXELS = 0.08  # a flat tile with this share of its pixels stepping is grainy
CAMERA_SPREAD = 0.55  # edge_spread below this: edges spread by a lens (screenshots measured >= 0.6)
CAMERA_GRAIN = 0.6  # grain_share at least this: grain nearly everywhere (camera frames >= 0.73, screenshots <= 0.7)


def step_map(image: np.ndarray) -> np.ndarray:
    """Per pixel of an RGB image, the largest jump in grey levels (any channel) between its
    neighbours on either side, across or down (an antialiased edge spreads over two pixels)."""
    pixels = np.pad(image.astype(np.int16), ((1, 1), (1, 1), (0, 0)), mode="edge")
    dx = np.abs(pixels[1:-1, 2:] - pixels[1:-1, :-2]).max(axis=2)
    dy = np.abs(pixels[2:, 1:-1] - pixels[:-2, 1:-1]).max(axis=2)
    return np.maximum(dx, dy)


def edge_map(image: np.ndarray, min_step: int, steps: np.ndarray | None = None) -> np.ndarray:
    """uint8 mask (255 at edges) of an RGB image: where a pixel's neighbours step at least `min_step`."""
    steps = step_map(image) if steps is None else steps
    return ((steps >= min_step) * 255).astype(np.uint8)


def work_copy(image: np.ndarray, work_width: int, grain_quantum: int = GRAIN_QUANTUM) -> tuple[np.ndarray, float]:
    """A copy at most `work_width` pixels wide, and the factor from work pixels back to image pixels;
    a camera's frame with its edges steepened and its grain flattened (`grain_quantum` grey levels,
    0: kept as it is)."""
    height, width = image.shape[:2]
    small, scale = image, 1.0
    if width > work_width:
        small = cv2.resize(
            image, (work_width, max(1, round(height * work_width / width))), interpolation=cv2.INTER_AREA
        )
        scale = width / work_width
    if grain_quantum > 1 and camera_frame(image, small):
        small = without_grain(steepened(small), grain_quantum)
    return small, scale


def edge_spread(image: np.ndarray, strong: int = 60) -> float:
    """How much of a strong edge's jump (at least `strong` grey levels over three pixels, across)
    its steepest one-pixel step holds, the median over the image: about 1 on a rendered screen,
    whose edges are crisp (antialiasing shares a jump between two pixels at most), near 0.45 on a
    camera's frame, whose lens spreads every edge over several pixels."""
    rows = np.ascontiguousarray(image[::3])  # every third row is plenty to measure edges across
    one = three = None
    for channel in cv2.split(rows):  # OpenCV on uint8: the same steps as int16 arithmetic, ~20x faster
        one = _larger(one, cv2.absdiff(channel[:, 1:], channel[:, :-1]))
        three = _larger(three, cv2.absdiff(channel[:, 3:], channel[:, :-3]))
    steepest = cv2.max(cv2.max(one[:, :-2], one[:, 1:-1]), one[:, 2:])
    jumps = three >= strong
    if not jumps.any():
        return 1.0
    return float(np.median(steepest[jumps].astype(np.float64) / three[jumps]))


def _larger(so_far: np.ndarray | None, steps: np.ndarray) -> np.ndarray:
    return steps if so_far is None else cv2.max(so_far, steps)


def grain_share(small: np.ndarray, tile: int = GRAIN_TILE) -> float:
    """Of the flat tiles of a work copy (`tile` px squares nearly all away from any edge), the share
    whose flat pixels step by a level or more often (sensor grain lies on every flat surface; a
    rendered screen's surfaces are flat, its gradients few)."""
    steps = step_map(small)
    quiet = _quiet(steps)
    grain = quiet & (steps >= 1)
    rows, cols = steps.shape[0] // tile, steps.shape[1] // tile
    if not rows or not cols:
        return 0.0
    quiet_tiles = quiet[: rows * tile, : cols * tile].reshape(rows, tile, cols, tile).mean(axis=(1, 3))
    grain_tiles = grain[: rows * tile, : cols * tile].reshape(rows, tile, cols, tile).mean(axis=(1, 3))
    flat = quiet_tiles >= 0.9
    if not flat.any():
        return 0.0
    return float(np.mean(grain_tiles[flat] / quiet_tiles[flat] >= GRAIN_PIXELS))


def camera_frame(image: np.ndarray, small: np.ndarray) -> bool:
    """A camera's (rectified) frame, not a screenshot: its edges spread by a lens and grain on its
    flat surfaces nearly everywhere. Both are needed: an enlarged screenshot has soft edges but no
    grain; a screenshot with gradients or a wallpaper shows 'grain' in places but crisp edges."""
    return edge_spread(image) < CAMERA_SPREAD and grain_share(small) >= CAMERA_GRAIN


def steepened(small: np.ndarray, amount: float = 1.0, sigma: float = 1.5) -> np.ndarray:
    """A camera frame's edges, which the lens spread over a few pixels, made steep again: an unsharp
    mask (`amount` of the difference from a `sigma` px blur) held within each pixel's 3x3 neighbours'
    range, so that it draws no halo beside an edge (a halo would read as a picture's shading)."""
    pixels = small.astype(np.float32)
    around = np.ones((3, 3), np.uint8)
    low, high = cv2.erode(small, around).astype(np.float32), cv2.dilate(small, around).astype(np.float32)
    sharp = pixels + amount * (pixels - cv2.GaussianBlur(pixels, (0, 0), sigma))
    return np.round(np.clip(sharp, low, high)).astype(np.uint8)


def without_grain(small: np.ndarray, quantum: int, window: int = 3) -> np.ndarray:
    """The pixels away from every edge set to the mean of the quiet pixels around them (`window`
    px square), rounded to multiples of `quantum` grey levels: a flat surface seen through grain
    becomes flat again (one colour), while every edge, which steps far more, stays as it was."""
    quiet = _quiet(step_map(small))
    weight = cv2.blur(quiet.astype(np.float32), (window, window))
    mean = (
        cv2.blur(small.astype(np.float32) * quiet[:, :, None], (window, window)) / np.maximum(weight, 1e-6)[:, :, None]
    )
    rounded = (np.round(mean / quantum) * quantum).clip(0, 255).astype(np.uint8)
    return np.where(quiet[:, :, None], rounded, small)


def _quiet(steps: np.ndarray) -> np.ndarray:
    """Pixels with no neighbour within one pixel stepping QUIET_STEP or more: away from every edge."""
    return cv2.dilate((steps >= QUIET_STEP).astype(np.uint8), np.ones((3, 3), np.uint8)) == 0


def bar_tops(image: np.ndarray, depth: int) -> list[int]:
    """Rows where a bar or a keyboard begins: from there down, `depth` rows of one flat colour
    across the whole width, a colour other than the page's and than that of the screen's sides
    just above (which the rows between a keyboard's keys share)."""
    pixels = image.astype(np.int16)
    middle = np.median(pixels[:, ::16], axis=1)
    flat = (np.abs(pixels[:, ::4] - middle[:, None, :]).max(axis=2) <= 2).mean(axis=1) >= 0.97
    colours, counts = np.unique(np.round(middle[flat]).astype(np.int16), axis=0, return_counts=True)
    if not len(colours) or len(flat) <= depth + 3:
        return []
    page = colours[int(np.argmax(counts))]

    def other(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.abs(a - b).max(axis=-1) > 3

    ys = np.arange(3, len(flat) - depth)
    sides = np.minimum(other(pixels[ys - 3, 0], middle[ys]), other(pixels[ys - 3, -1], middle[ys]))
    start = flat[ys] & other(middle[ys], page) & ~(flat[ys - 1] & ~other(middle[ys - 1], middle[ys])) & sides
    tops = []
    for y in ys[start]:
        if all(flat[y + k] and not other(middle[y + k], middle[y]) for k in range(1, depth)):
            tops.append(int(y))
    return tops


def without_bar_tops(edges: np.ndarray, image: np.ndarray, depth: int) -> np.ndarray:
    """The edge map less the edges along the top of a bar or a keyboard: what the bar cuts off (the
    cards of a grid scrolled under it) then stays apart instead of joining along that line."""
    tops = bar_tops(image, depth)
    if not tops:
        return edges
    out = edges.copy()
    for y in tops:  # only where the page meets the bar: what the bar cuts keeps its outline
        page = np.abs(image[y - 3].astype(np.int16) - image[y - 3, 0]).max(axis=1) <= 3
        out[max(0, y - 2) : y + 1, page] = 0
    return out
