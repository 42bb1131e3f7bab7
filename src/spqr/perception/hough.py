"""Straight lines through image points: a Hough transform that takes out one line at a time.

Every point votes once per angle bin for u cos(t) + v sin(t) = r (1 px bins); the strongest
cell gives a line, its points (within `tolerance` px) are refitted by total least squares,
split where they leave gaps wider than `max_gap` px, and the longest stretch is taken out of
the accumulator (its votes removed) before the next peak is sought. Removing votes, rather
than suppressing a neighbourhood, is what keeps two nearly parallel lines (the two sides of
a thick near line, or a line and a parallel one behind it) from being found twice or missed.
One numba call per image.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np


@dataclass(frozen=True, slots=True)
class HoughParams:
    """Angle bins over [0, pi), inlier distance and gap (px), the fewest points of a line."""

    angles: int = 180
    tolerance: float = 1.5
    max_gap: float = 8.0
    min_points: int = 12
    max_lines: int = 8


def hough_labels(points: np.ndarray, width: int, height: int,
                 params: HoughParams = HoughParams()) -> np.ndarray:
    """The line index (N,) of every point (u, v), lines numbered strongest first; -1: none."""
    if len(points) < params.min_points:
        return np.full(len(points), -1, dtype=np.int64)
    theta = (np.arange(params.angles) + 0.5) * math.pi / params.angles
    return _extract(np.ascontiguousarray(points, dtype=np.float64), np.cos(theta),
                    np.sin(theta), math.hypot(width, height) + 1.0, params.tolerance,
                    params.max_gap, params.min_points, params.max_lines)


def hough_lines(points: np.ndarray, width: int, height: int,
                params: HoughParams = HoughParams()) -> list[np.ndarray]:
    """The point sets (each (K, 2) u, v) of the straight lines found, strongest first."""
    line_of = hough_labels(points, width, height, params)
    return [points[line_of == k] for k in range(int(line_of.max(initial=-1)) + 1)]


@numba.njit(cache=True, nogil=True)
def _vote(points, chosen, cos_t, sin_t, offset, acc, sign):
    """Add (sign 1) or remove (-1) the votes of the chosen points."""
    for i in range(points.shape[0]):
        if chosen[i]:
            u, v = points[i, 0], points[i, 1]
            for t in range(cos_t.shape[0]):
                acc[t, int(math.floor(u * cos_t[t] + v * sin_t[t] + offset))] += sign


@numba.njit(cache=True, nogil=True)
def _vote_all(points, cos_t, sin_t, offset, acc, min_points):
    """Every point's votes; the flat indices of the cells that reach `min_points`, in
    ascending order (as a scan of the whole accumulator would list them, at the cost of
    the votes alone: the accumulator has ~95000 cells, a frame ~20000 votes)."""
    width = acc.shape[1]
    strong = []
    for i in range(points.shape[0]):
        u, v = points[i, 0], points[i, 1]
        for t in range(cos_t.shape[0]):
            r = int(math.floor(u * cos_t[t] + v * sin_t[t] + offset))
            acc[t, r] += 1
            if acc[t, r] == min_points:
                strong.append(t * width + r)
    return np.sort(np.array(strong, dtype=np.int64))


@numba.njit(cache=True, nogil=True)
def _near(points, free, nx, ny, r, tolerance):
    """Free points within `tolerance` of the line nx u + ny v = r."""
    out = np.zeros(points.shape[0], dtype=np.bool_)
    for i in range(points.shape[0]):
        out[i] = free[i] and abs(points[i, 0] * nx + points[i, 1] * ny - r) <= tolerance
    return out


@numba.njit(cache=True, nogil=True)
def _fit(points, chosen):
    """(nx, ny, r) of the total-least-squares line through the chosen points."""
    n, su, sv = 0, 0.0, 0.0
    for i in range(points.shape[0]):
        if chosen[i]:
            n += 1
            su += points[i, 0]
            sv += points[i, 1]
    mu, mv = su / n, sv / n
    cuu, cvv, cuv = 0.0, 0.0, 0.0
    for i in range(points.shape[0]):
        if chosen[i]:
            du, dv = points[i, 0] - mu, points[i, 1] - mv
            cuu += du * du
            cvv += dv * dv
            cuv += du * dv
    # direction of largest spread at angle a; the normal is perpendicular to it
    a = 0.5 * math.atan2(2.0 * cuv, cuu - cvv)
    nx, ny = -math.sin(a), math.cos(a)
    return nx, ny, nx * mu + ny * mv


@numba.njit(cache=True, nogil=True)
def _longest_stretch(points, chosen, nx, ny, max_gap):
    """The chosen points narrowed to their longest run along the line without a gap."""
    idx = np.flatnonzero(chosen)
    along = np.empty(idx.shape[0])
    for k in range(idx.shape[0]):
        along[k] = -ny * points[idx[k], 0] + nx * points[idx[k], 1]
    order = np.argsort(along)
    best_start, best_len, start = 0, 0, 0
    for k in range(1, order.shape[0] + 1):
        if k == order.shape[0] or along[order[k]] - along[order[k - 1]] > max_gap:
            if k - start > best_len:
                best_start, best_len = start, k - start
            start = k
    out = np.zeros(points.shape[0], dtype=np.bool_)
    for k in range(best_start, best_start + best_len):
        out[idx[order[k]]] = True
    return out, best_len


@numba.njit(cache=True, nogil=True)
def _extract(points, cos_t, sin_t, offset, tolerance, max_gap, min_points, max_lines):
    """Line index of every point (-1: none), lines numbered strongest first."""
    n = points.shape[0]
    acc = np.zeros((cos_t.shape[0], int(2.0 * offset) + 2), dtype=np.int32)
    free = np.ones(n, dtype=np.bool_)
    line_of = np.full(n, -1, dtype=np.int64)
    # votes only ever go down: the cells that can still win are those strong enough now
    cells = _vote_all(points, cos_t, sin_t, offset, acc, min_points)
    flat = acc.reshape(-1)  # a view: the votes taken out below show in it
    found = 0
    for _ in range(4 * max_lines):  # each pass takes a line or clears a cell
        if found == max_lines or cells.shape[0] == 0:
            break
        best = cells[np.argmax(flat[cells])]  # the first of equals, as over the whole array
        t, r = best // acc.shape[1], best % acc.shape[1]
        if acc[t, r] < min_points:
            break
        nx, ny, rr = cos_t[t], sin_t[t], r + 0.5 - offset
        near = _near(points, free, nx, ny, rr, tolerance)
        if near.sum() >= 2:
            nx, ny, rr = _fit(points, near)
            near = _near(points, free, nx, ny, rr, tolerance)
        taken, count = _longest_stretch(points, near, nx, ny, max_gap)
        if count < min_points:
            acc[t, r] = 0  # a peak of scattered points: no line there
            continue
        _vote(points, taken, cos_t, sin_t, offset, acc, -1)
        for i in range(n):
            if taken[i]:
                free[i] = False
                line_of[i] = found
        found += 1
    return line_of
