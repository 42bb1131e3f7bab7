"""The centre circle among the field-line points on the ground (radius known, FIELD.md).

Found before the straight lines so that its chords do not pass for short field lines: each
ground point votes for the centres `radius` away from it (a Hough transform for circles of
one radius, on a grid of `cell` mm); the best centre is refined on its inliers, and it counts
when they lie all around it (`min_sectors`), which lines crossing it never do. One numba call.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from spqr.field import FIELD


@dataclass(frozen=True, slots=True)
class CircleParams:
    radius: float = FIELD.center_circle_radius  # mm, to the middle of the line
    cell: float = 25.0  # mm, centre grid
    directions: int = 48  # votes per point
    voters: int = 300  # points that vote (evenly spread), all of them are checked after
    tolerance: float = 30.0  # mm off the circle ...
    tolerance_ratio: float = 0.01  # ... plus this share of the point's distance
    min_points: int = 15
    sectors: int = 12  # of the circle around the centre ...
    min_sectors: int = 5  # ... that must hold inliers (lines crossing it fill two to four)
    max_range: float = 3500.0  # mm: farther points do not vote (the vote grid spans them all)


@numba.njit(cache=True, nogil=True)
def _best_cell(points, ring_x, ring_y, x0, y0, cell, nx, ny):
    """Centre (x - x0, y - y0) of the grid cell most points vote for (each for the centres
    on a ring around it)."""
    counts = np.zeros((nx, ny), dtype=np.int32)
    for i in range(points.shape[0]):
        for k in range(ring_x.shape[0]):
            cx = int((points[i, 0] + ring_x[k] - x0) / cell)
            cy = int((points[i, 1] + ring_y[k] - y0) / cell)
            if 0 <= cx < nx and 0 <= cy < ny:
                counts[cx, cy] += 1
    best = np.argmax(counts)
    return (best // ny + 0.5) * cell, (best % ny + 0.5) * cell


@numba.njit(cache=True, nogil=True)
def _inliers(ground, tolerance, cx, cy, radius):
    """Points within their tolerance of the circle about (cx, cy)."""
    out = np.empty(ground.shape[0], dtype=np.bool_)
    for i in range(ground.shape[0]):
        r = math.hypot(ground[i, 0] - cx, ground[i, 1] - cy)
        out[i] = abs(r - radius) <= tolerance[i]
    return out


@numba.njit(cache=True, nogil=True)
def _find(ground, distances, radius, cell, directions, voters, tolerance, tolerance_ratio,
          min_points, sectors, min_sectors):
    """(found, centre x, y, inlier mask): the vote, three refinements on the inliers, the
    sector check."""
    n = ground.shape[0]
    step = max(1, n // voters)
    voting = ground[::step]
    lx, ly = voting[:, 0].min() - radius, voting[:, 1].min() - radius
    nx = int(math.ceil((voting[:, 0].max() + radius - lx) / cell)) + 1
    ny = int(math.ceil((voting[:, 1].max() + radius - ly) / cell)) + 1
    a = np.arange(directions) * (2 * math.pi / directions)
    bx, by = _best_cell(voting, radius * np.cos(a), radius * np.sin(a), lx, ly, cell, nx, ny)
    cx, cy = lx + bx, ly + by
    tol = tolerance + tolerance_ratio * distances
    for _ in range(3):  # move the centre to where its inliers say it is
        inside = _inliers(ground, tol, cx, cy, radius)
        count = inside.sum()
        if count < min_points:
            return False, cx, cy, inside
        sx, sy = 0.0, 0.0
        for i in range(n):
            if inside[i]:
                ox, oy = ground[i, 0] - cx, ground[i, 1] - cy
                r = math.hypot(ox, oy)
                sx += ground[i, 0] - radius * ox / r
                sy += ground[i, 1] - radius * oy / r
        cx, cy = sx / count, sy / count
    inside = _inliers(ground, tol, cx, cy, radius)
    if inside.sum() < min_points:
        return False, cx, cy, inside
    held = np.zeros(sectors, dtype=np.bool_)  # sectors about the centre that hold an inlier
    for i in range(n):
        if inside[i]:
            angle = math.atan2(ground[i, 1] - cy, ground[i, 0] - cx)
            held[int(math.floor((angle + math.pi) / (2 * math.pi) * sectors)) % sectors] = True
    return held.sum() >= min_sectors, cx, cy, inside


def find_center_circle(ground: np.ndarray, distances: np.ndarray,
                       params: CircleParams = CircleParams()
                       ) -> tuple[np.ndarray, np.ndarray] | None:
    """(centre x, y, inlier mask) of the centre circle among robot-frame ground points
    (N, 2) at `distances` (mm) from the camera, or None."""
    near = np.asarray(distances) <= params.max_range  # a point just below the horizon
    if np.count_nonzero(near) < params.min_points:  # lies km away: a grid too big to allocate
        return None
    found, cx, cy, inliers = _find(
        np.ascontiguousarray(ground[near], dtype=np.float64),
        np.ascontiguousarray(distances[near], dtype=np.float64), params.radius, params.cell,
        params.directions, params.voters, params.tolerance, params.tolerance_ratio,
        params.min_points, params.sectors, params.min_sectors)
    if not found:
        return None
    on_circle = np.zeros(len(ground), dtype=bool)
    on_circle[near] = inliers
    return np.array([cx, cy]), on_circle
