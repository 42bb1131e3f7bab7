"""Field lines: white-on-green points, Hough lines in the image, fitted again on the ground.

The image lines are only where to look: each one's points are projected to the ground
through the camera matrix and refitted there (total least squares), which gives the robot-
frame (theta, rho) of the seed's eq. 3 directly, rejects curves (the centre circle's chords
leave large residuals on the ground) and drops what lies beyond `max_range`, where a pixel
covers too much ground to be trusted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba
import numpy as np

from spqr.field import FIELD
from spqr.perception.center_circle import CircleParams, find_center_circle
from spqr.perception.hough import HoughParams, hough_labels
from spqr.perception.line_points import line_points
from spqr.perception.projection import Projection
from spqr.representations.percepts import LineSegmentPercept


@dataclass(frozen=True, slots=True)
class LineParams:
    """How thin a white stretch must be to be a line, and what a line on the ground must be."""

    line_width: float = FIELD.line_width  # mm
    width_slack: float = 2.2  # a stretch may be this many line widths (scan angle, blur)
    width_margin: float = 2.0  # px added to that
    gap: int = 2  # px of other classes allowed between white and green
    max_range: float = 3500.0  # mm from the camera on the ground
    min_length: float = 100.0  # mm
    max_residual: float = 25.0  # mm rms of the points about their ground line ...
    residual_ratio: float = 0.015  # ... plus this share of their distance
    merge_angle: float = math.radians(8.0)  # pieces this close in direction ...
    merge_offset: float = 60.0  # ... and this close (mm, + residual_ratio of distance): one line
    hough: HoughParams = field(default_factory=HoughParams)
    circle: CircleParams = field(default_factory=CircleParams)


def width_limits(projection: Projection, params: LineParams) -> tuple[np.ndarray, np.ndarray]:
    """Per row, the widest (px) a line may look in a column scan and in a row scan: the
    ground one pixel covers down and across the image at the middle column; 0 for rows that
    see no ground or only ground beyond `max_range`."""
    k = projection.intrinsics
    return _limits(np.ascontiguousarray(projection.camera), k.cu, k.cv, k.fu, k.fv, k.height,
                   k.width, params.width_slack * params.line_width, params.width_margin,
                   params.max_range)


@numba.njit(cache=True, nogil=True)
def _ground(camera, cu, cv, fu, fv, u, v):
    """(hit, x, y): where the ray through (u, v) meets the carpet (as Projection.ground)."""
    a, b = -(u - cu) / fu, -(v - cv) / fv
    dx = camera[0, 0] + camera[0, 1] * a + camera[0, 2] * b
    dy = camera[1, 0] + camera[1, 1] * a + camera[1, 2] * b
    dz = camera[2, 0] + camera[2, 1] * a + camera[2, 2] * b
    if dz >= -1e-9:
        return False, 0.0, 0.0
    t = -camera[2, 3] / dz
    return True, camera[0, 3] + t * dx, camera[1, 3] + t * dy


@numba.njit(cache=True, nogil=True)
def _on_ground(camera, cu, cv, fu, fv, points):
    """(xy, hit, distance from the camera) of image points on the carpet; NaN for misses."""
    n = points.shape[0]
    xy, hits, reach = np.full((n, 2), np.nan), np.zeros(n, dtype=np.bool_), np.full(n, np.nan)
    for i in range(n):
        hit, x, y = _ground(camera, cu, cv, fu, fv, points[i, 0], points[i, 1])
        if hit:
            xy[i, 0], xy[i, 1], hits[i] = x, y, True
            reach[i] = math.hypot(x - camera[0, 3], y - camera[1, 3])
    return xy, hits, reach


@numba.njit(cache=True, nogil=True)
def _limits(camera, cu, cv, fu, fv, h, w, reach, margin, max_range):
    down, across = np.zeros(h), np.zeros(h)
    mid = w / 2
    for j in range(h):
        hit_t, tx, ty = _ground(camera, cu, cv, fu, fv, mid, j)
        hit_b, bx, by = _ground(camera, cu, cv, fu, fv, mid, j + 1.0)
        hit_s, sx, sy = _ground(camera, cu, cv, fu, fv, mid + 1.0, j + 0.5)
        cx, cy = 0.5 * (tx + bx), 0.5 * (ty + by)
        if not (hit_t and hit_b and hit_s) or math.hypot(cx - camera[0, 3],
                                                         cy - camera[1, 3]) > max_range:
            continue
        step_down, step_across = math.hypot(bx - tx, by - ty), math.hypot(sx - cx, sy - cy)
        down[j] = reach / step_down + margin if step_down > 0 else math.inf
        across[j] = reach / step_across + margin if step_across > 0 else math.inf
    return down, across


@numba.njit(cache=True, nogil=True)
def _segment(xy, max_residual, residual_ratio, min_length):
    """(ok, x1, y1, x2, y2, theta, rho, residual) of the total-least-squares line through
    ground points; not ok when too curved or too short."""
    n = xy.shape[0]
    mx, my = xy[:, 0].mean(), xy[:, 1].mean()
    cuu, cvv, cuv = 0.0, 0.0, 0.0
    for i in range(n):
        dx, dy = xy[i, 0] - mx, xy[i, 1] - my
        cuu += dx * dx
        cvv += dy * dy
        cuv += dx * dy
    a = 0.5 * math.atan2(2.0 * cuv, cuu - cvv)  # the direction of largest spread
    ux, uy, nx, ny = math.cos(a), math.sin(a), -math.sin(a), math.cos(a)
    squares, lo, hi = 0.0, math.inf, -math.inf
    for i in range(n):
        dx, dy = xy[i, 0] - mx, xy[i, 1] - my
        off = dx * nx + dy * ny
        squares += off * off
        along = dx * ux + dy * uy
        lo, hi = min(lo, along), max(hi, along)
    residual = math.sqrt(squares / n)
    x1, y1, x2, y2 = mx + lo * ux, my + lo * uy, mx + hi * ux, my + hi * uy
    if (residual > max_residual + residual_ratio * math.hypot(mx, my)
            or math.hypot(x2 - x1, y2 - y1) < min_length):
        return False, x1, y1, x2, y2, 0.0, 0.0, residual
    rho = nx * mx + ny * my
    if rho < 0.0:
        nx, ny, rho = -nx, -ny, -rho
    return True, x1, y1, x2, y2, math.atan2(ny, nx), rho, residual


def fit_segment(xy: np.ndarray, params: LineParams) -> LineSegmentPercept | None:
    """The robot-frame segment through ground points, or None when they are no straight
    line (too few, too short, too curved)."""
    if len(xy) < max(2, params.hough.min_points // 2):
        return None
    ok, x1, y1, x2, y2, theta, rho, residual = _segment(
        np.ascontiguousarray(xy, dtype=np.float64), params.max_residual,
        params.residual_ratio, params.min_length)
    if not ok:
        return None
    # many points close to their line: sure; few or scattered ones: less so
    confidence = min(1.0, len(xy) / 40.0) / (1.0 + residual / params.max_residual)
    return LineSegmentPercept(x1, y1, x2, y2, theta, rho, confidence)


@dataclass(slots=True)
class FieldLines:
    """What the white-on-green points of one image make: straight segments (robot frame),
    the centre circle's centre if seen, and the points themselves (u, v), for viewers."""

    segments: list[LineSegmentPercept]
    circle: tuple[float, float] | None
    points: np.ndarray


def detect_lines(classes: np.ndarray, projection: Projection,
                 allowed: np.ndarray | None = None, params: LineParams = LineParams()
                 ) -> FieldLines:
    """The field lines in a class image; `allowed` (H x W bool) masks out where no line
    point may come from (robots, beacons)."""
    h, w = classes.shape
    down_px, across_px = width_limits(projection, params)
    mask = np.ones((h, w), dtype=np.bool_) if allowed is None else allowed
    points = line_points(classes, down_px, across_px, mask, params.gap)
    circle = None
    k = projection.intrinsics
    xy, hits, reach = _on_ground(np.ascontiguousarray(projection.camera), k.cu, k.cv, k.fu,
                                 k.fv, points)
    keep = np.ones(len(points), dtype=bool)
    if hits.any():
        found = find_center_circle(xy[hits], reach[hits], params.circle)
        if found is not None:
            centre, on_circle = found
            keep[np.flatnonzero(hits)[on_circle]] = False
            circle = (float(centre[0]), float(centre[1]))
    # each image line's points on the ground (projected once, above), within max_range
    labels = hough_labels(points[keep], w, h, params.hough)
    near = hits[keep] & (reach[keep] <= params.max_range)
    ground = xy[keep]
    pieces = [ground[(labels == k) & near] for k in range(int(labels.max(initial=-1)) + 1)]
    return FieldLines(merged(pieces, params), circle, points)


def _collinear(a: LineSegmentPercept, b: LineSegmentPercept, params: LineParams) -> bool:
    """Whether two segments are pieces of one line (a far line's stair steps in the image
    come out of the Hough transform as pieces a few degrees apart)."""
    turn = abs(math.remainder(a.theta - b.theta, math.pi))
    mx, my = 0.5 * (b.x1 + b.x2), 0.5 * (b.y1 + b.y2)
    offset = abs(mx * math.cos(a.theta) + my * math.sin(a.theta) - a.rho)
    return turn <= params.merge_angle and offset <= (params.merge_offset
                                                     + params.residual_ratio * math.hypot(mx, my))


def merged(pieces: list[np.ndarray], params: LineParams) -> list[LineSegmentPercept]:
    """Segments of the ground point sets, collinear ones fitted together."""
    fits = [(xy, fit_segment(xy, params)) for xy in pieces]
    fits = [(xy, s) for xy, s in fits if s is not None]
    joined = True
    while joined:
        joined = False
        for i in range(len(fits)):
            for j in range(i + 1, len(fits)):
                if _collinear(fits[i][1], fits[j][1], params):
                    xy = np.concatenate([fits[i][0], fits[j][0]])
                    both = fit_segment(xy, params)
                    if both is not None:
                        fits[i] = (xy, both)
                        del fits[j]
                        joined = True
                        break
            if joined:
                break
    return [s for _, s in fits]
