"""Candidate screens in a grey image: bright regions, at a ladder of thresholds, whose outline is
nearly a quadrilateral (a lit screen inside its dark bezel, whatever the screen shows)."""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from .screen_quad import signed_area

# Dark themes sit a few grey levels above a black bezel, light themes far above: try many levels.
LADDER = (6, 8, 10, 12, 14, 17, 20, 24, 28, 34, 40, 50, 65, 80, 100, 125, 150, 180, 210)
MIN_FILL, MAX_FILL = 0.85, 1.1  # region area / its quadrilateral's area
MAX_HOLE = 0.3  # the largest dark hole inside, as a share of the region (a plate around a phone fails)
BORDER_PX = 2
RING_PX = 3
MAX_SURROUND = 0.8  # the ring around a screen (its bezel) is darker than the screen by at least this
MAX_CUT_SHARE = 0.5  # a region cut by the frame's edge and larger than this share of it is the table


@dataclass
class BrightQuad:
    corners: np.ndarray  # 4×2, clockwise on the image, in the searched image's pixels
    area: float
    fill: float
    level: int


@dataclass
class Search:
    quads: list[BrightQuad] = field(default_factory=list)
    cut_by_border: float = 0.0  # the largest quad-like region that touched the frame's edge (its area)


def quad_of_outline(hull: np.ndarray) -> np.ndarray | None:
    perimeter = cv2.arcLength(hull, True)
    for share in (0.01, 0.02, 0.03, 0.05, 0.08):
        approx = cv2.approxPolyDP(hull, share * perimeter, True)
        if len(approx) == 4:
            corners = approx.reshape(4, 2).astype(np.float64)
            return corners if signed_area(corners) > 0 else corners[::-1].copy()
        if len(approx) < 4:
            return None
    return None


def fit_sides(outline: np.ndarray, corners: np.ndarray, near_px: float = 3.0) -> np.ndarray:
    """Corners moved to where lines fitted to the outline's points along each side meet (the
    polygon's vertices sit on the outline, often short of a rounded or blurred corner)."""
    points = outline.reshape(-1, 2).astype(np.float64)
    lines = []
    for i in range(4):
        start, end = corners[i], corners[(i + 1) % 4]
        direction = end - start
        length = float(np.linalg.norm(direction))
        along = (points - start) @ direction / length**2
        across = np.abs((points - start) @ np.array([-direction[1], direction[0]]) / length)
        chosen = points[(along > 0.1) & (along < 0.9) & (across < near_px)]
        if len(chosen) < 5:
            return corners
        lines.append(cv2.fitLine(chosen.astype(np.float32), cv2.DIST_HUBER, 0, 0.01, 0.01).ravel())
    fitted = []
    for i in range(4):
        (dxa, dya, xa, ya), (dxb, dyb, xb, yb) = lines[i - 1], lines[i]
        matrix = np.array([[dxa, -dxb], [dya, -dyb]])
        if abs(np.linalg.det(matrix)) < 1e-6:
            return corners
        ta, _ = np.linalg.solve(matrix, np.array([xb - xa, yb - ya]))
        fitted.append((xa + ta * dxa, ya + ta * dya))
    fitted = np.array(fitted)
    return fitted if np.abs(fitted - corners).max() < 0.1 * np.linalg.norm(corners[0] - corners[2]) else corners


def surround_ratio(gray: np.ndarray, contour: np.ndarray) -> float:
    """Mean brightness of a thin ring just outside the region over that inside it: a lit screen in a
    dark bezel is far below 1, a patch of table cut out by a threshold is near it."""
    x, y, w, h = cv2.boundingRect(contour)
    pad = RING_PX + 1
    x0, y0 = max(0, x - pad), max(0, y - pad)
    x1, y1 = min(gray.shape[1], x + w + pad), min(gray.shape[0], y + h + pad)
    inside = np.zeros((y1 - y0, x1 - x0), np.uint8)
    cv2.drawContours(inside, [contour - (x0, y0)], -1, 1, -1)
    ring = cv2.dilate(inside, np.ones((2 * RING_PX + 1, 2 * RING_PX + 1), np.uint8)) - inside
    patch = gray[y0:y1, x0:x1]
    return float(patch[ring > 0].mean()) / max(1.0, float(patch[inside > 0].mean())) if ring.any() else 1.0


def find_bright_quads(gray: np.ndarray, min_area: float) -> Search:
    height, width = gray.shape
    otsu, _ = cv2.threshold(gray, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    kernel = np.ones((3, 3), np.uint8)
    search = Search()
    for level in sorted({int(otsu), *LADDER}):
        mask = cv2.morphologyEx((gray > level).astype(np.uint8), cv2.MORPH_OPEN, kernel)
        contours, hierarchy = cv2.findContours(mask, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
        if hierarchy is None:
            continue
        hierarchy = hierarchy[0]
        for index, contour in enumerate(contours):
            if hierarchy[index][3] != -1:
                continue
            area = cv2.contourArea(contour)
            if area < min_area:
                continue
            hull = cv2.convexHull(contour)
            corners = quad_of_outline(hull)
            if corners is None:
                continue
            quad_area = signed_area(corners)
            fill = area / quad_area if quad_area > 0 else 0.0
            if not MIN_FILL <= fill <= MAX_FILL:
                continue
            if surround_ratio(gray, contour) > MAX_SURROUND:
                continue
            x, y, w, h = cv2.boundingRect(contour)
            touched = (x <= BORDER_PX) + (y <= BORDER_PX) + (x + w >= width - BORDER_PX) + (y + h >= height - BORDER_PX)
            if touched:
                if touched <= 2 and area < MAX_CUT_SHARE * width * height:  # not the table around everything
                    search.cut_by_border = max(search.cut_by_border, area)
                continue
            corners = fit_sides(contour, corners)
            child, largest_hole = hierarchy[index][2], 0.0
            while child != -1:
                largest_hole = max(largest_hole, cv2.contourArea(contours[child]))
                child = hierarchy[child][0]
            if largest_hole > MAX_HOLE * area:
                continue
            search.quads.append(BrightQuad(corners, area, fill, level))
    return search
