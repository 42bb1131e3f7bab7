"""Circles through edge points, robust to the parts of the edge that are not the circle's.

The ball's outline is cut by the image border and by whatever stands in front of it; those
edge points lie inside the true circle. Candidate circles through every triple of a spread
subsample are scored by the edge points they pass within `tolerance` px of, weighted (a
RANSAC that tries every sample, so it is deterministic: one numba call); circles that would leave much of
the blob outside, or take in much of what cannot be the object, are refused, and the winner
is refined by least squares on its inliers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np


@dataclass(frozen=True, slots=True)
class Circle:
    """Centre (u, v) and radius in px; `support` the share of edge points on it, `residual`
    their rms distance from it (px)."""

    u: float
    v: float
    radius: float
    support: float
    residual: float


@numba.njit(cache=True, nogil=True)
def _picks(count: int, samples: int) -> np.ndarray:
    """Indices of an evenly spread subsample of `count` points (sorted, distinct)."""
    return np.unique(np.round(np.linspace(0, count - 1, min(count, samples))).astype(np.int64))


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _best_triple(edges, weights, inside, outside, picks, tolerance, max_left_out,
                 max_taken_in, outside_area):
    """(centre u, v, radius, weighted support) of the best circle through a triple of the
    picked edge points, triples in lexicographic order, the first of equals winning;
    support -1 when none passes. Circles that leave out too much of the blob or take in
    too much of what is not the object are refused (checked only for circles that would
    beat the best so far)."""
    best, bu, bv, br = -1.0, 0.0, 0.0, 0.0
    k = picks.shape[0]
    rest = np.empty(edges.shape[0] + 1)  # rest[e]: the most the edges from e on can add
    rest[edges.shape[0]] = 0.0
    for e in range(edges.shape[0] - 1, -1, -1):
        rest[e] = rest[e + 1] + weights[e]
    most_left_out = max_left_out * inside.shape[0]
    for i in range(k):
        ax, ay = edges[picks[i], 0], edges[picks[i], 1]
        sa = ax * ax + ay * ay
        for j in range(i + 1, k):
            bx, by = edges[picks[j], 0], edges[picks[j], 1]
            sb = bx * bx + by * by
            for m in range(j + 1, k):
                cx, cy = edges[picks[m], 0], edges[picks[m], 1]
                sc = cx * cx + cy * cy
                d = 2.0 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
                cu = (sa * (by - cy) + sb * (cy - ay) + sc * (ay - by)) / d
                cv = (sa * (cx - bx) + sb * (ax - cx) + sc * (bx - ax)) / d
                r = math.sqrt((ax - cu) ** 2 + (ay - cv) ** 2)
                if not (math.isfinite(r) and r > 0.5):
                    continue
                total = 0.0
                for e in range(edges.shape[0]):
                    if total + rest[e] <= best:  # cannot beat the best any more
                        break
                    if abs(math.hypot(edges[e, 0] - cu, edges[e, 1] - cv) - r) <= tolerance:
                        total += weights[e]
                if total <= best:
                    continue
                left_out = 0
                for e in range(inside.shape[0]):
                    if math.hypot(inside[e, 0] - cu, inside[e, 1] - cv) > r + tolerance:
                        left_out += 1
                        if left_out > most_left_out:
                            break
                if left_out > most_left_out:
                    continue
                most_taken = max_taken_in * math.pi * r * r
                taken = 0
                for e in range(outside.shape[0]):
                    if math.hypot(outside[e, 0] - cu, outside[e, 1] - cv) < r - tolerance:
                        taken += 1
                        if taken * outside_area > most_taken:
                            break
                if taken * outside_area <= most_taken:
                    best, bu, bv, br = total, cu, cv, r
    return bu, bv, br, best


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _least_squares(points: np.ndarray) -> tuple[float, float, float]:
    """Algebraic (Kasa) circle fit, then a few Gauss-Newton steps on the geometric error:
    (centre u, v, radius)."""
    n = points.shape[0]
    a = np.ones((n, 3))
    a[:, :2] = points
    b = points[:, 0] ** 2 + points[:, 1] ** 2
    sol = np.linalg.lstsq(a, b)[0]
    cu, cv = sol[0] / 2.0, sol[1] / 2.0
    radius = math.sqrt(max(sol[2] + cu * cu + cv * cv, 1e-9))
    jac = np.empty((n, 3))
    res = np.empty(n)
    for _ in range(5):
        for i in range(n):
            du, dv = points[i, 0] - cu, points[i, 1] - cv
            dist = max(math.sqrt(du * du + dv * dv), 1e-9)
            jac[i, 0], jac[i, 1], jac[i, 2] = -du / dist, -dv / dist, -1.0
            res[i] = radius - dist
        step = np.linalg.lstsq(jac, res)[0]
        cu, cv, radius = cu + step[0], cv + step[1], radius + step[2]
    return cu, cv, radius


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _fit(edges, weights, inside, outside, outside_area, tolerance, samples, max_left_out,
         max_taken_in):
    """(u, v, radius, support, residual) of the best circle; radius -1 when none."""
    cu, cv, r, score = _best_triple(edges, weights, inside, outside,
                                    _picks(edges.shape[0], samples), tolerance, max_left_out,
                                    max_taken_in, outside_area)
    if score < 3:
        return 0.0, 0.0, -1.0, 0.0, 0.0
    n = edges.shape[0]
    on = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        on[i] = abs(math.hypot(edges[i, 0] - cu, edges[i, 1] - cv) - r) <= tolerance
    if on.sum() >= 4:
        cu, cv, r = _least_squares(edges[on])
    near, squares = 0, 0.0
    for i in range(n):
        err = abs(math.hypot(edges[i, 0] - cu, edges[i, 1] - cv) - r)
        if err <= 2 * tolerance:
            near += 1
            squares += err * err
    residual = math.sqrt(squares / near) if near else tolerance
    return cu, cv, r, near / n, residual


def fit_circle(edges: np.ndarray, weights: np.ndarray, inside: np.ndarray,
               outside: np.ndarray, outside_area: float, tolerance: float = 1.0,
               samples: int = 14, max_left_out: float = 0.15, max_taken_in: float = 0.1
               ) -> Circle | None:
    """The circle best supported by edge points (N, 2) with `weights` (N,), that leaves at
    most `max_left_out` of the blob's pixel centres `inside` (M, 2) outside it and covers
    at most `max_taken_in` of its area with `outside` points (K, 2, each standing for
    `outside_area` px: what cannot be the object); None with too few points."""
    if len(edges) < 5:
        return None
    u, v, radius, support, residual = _fit(
        np.ascontiguousarray(edges, dtype=np.float64), np.asarray(weights, dtype=np.float64),
        np.ascontiguousarray(inside, dtype=np.float64),
        np.ascontiguousarray(outside, dtype=np.float64), float(outside_area), tolerance,
        samples, max_left_out, max_taken_in)
    return None if radius < 0 else Circle(u, v, radius, support, residual)
