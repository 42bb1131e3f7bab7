"""Sensor resetting (Lenser & Veloso, ICRA 2000): poses sampled from the percepts themselves.

With one landmark of known position and distance the robot lies on a "donut" around it, at
the measured distance, facing so that the landmark has the measured bearing; with two or
more, a pair's bearings and the nearer one's distance fix the pose (triangulation). Every
sample carries Gaussian noise (seed report §4.2).

`anchors` rows: landmark x, y (team frame), distance, bearing, distance sigma (relative),
bearing sigma — as `spqr.localization.percepts.Observations.anchors`.
"""

from __future__ import annotations

import numpy as np

from spqr.localization.particles import wrap


def donut(anchor: np.ndarray, n: int, rng: np.random.Generator, xy_sigma: float = 0.0,
          theta_sigma: float = 0.0, bounds: tuple[float, float] | None = None,
          near: np.ndarray | None = None) -> np.ndarray:
    """(n, 3) poses on the ring of radius `distance` around one landmark.

    `near` (m <= n rows of x, y): the first m poses lie on the ring where it is nearest these
    points (a cloud that misfits the landmark by a little is moved onto the ring, not thrown
    across the field), the rest all around it. `bounds` (half-extents x, y of the carpet):
    points of the rest off it are drawn again (a few times).
    """
    lx, ly, dist, bearing, dsig, bsig = anchor
    phi = rng.uniform(-np.pi, np.pi, n)
    m = 0 if near is None else min(len(near), n)
    if m:
        phi[:m] = np.arctan2(near[:m, 1] - ly, near[:m, 0] - lx)
    if bounds is not None:
        for _ in range(4):
            out = _outside(lx + dist * np.cos(phi), ly + dist * np.sin(phi), bounds)
            out[:m] = False
            if not out.any():
                break
            phi[out] = rng.uniform(-np.pi, np.pi, int(out.sum()))
    radius = dist * np.exp(dsig * rng.standard_normal(n))
    x = lx + radius * np.cos(phi) + xy_sigma * rng.standard_normal(n)
    y = ly + radius * np.sin(phi) + xy_sigma * rng.standard_normal(n)
    seen = bearing + bsig * rng.standard_normal(n)
    theta = np.arctan2(ly - y, lx - x) - seen + theta_sigma * rng.standard_normal(n)
    return np.column_stack((x, y, wrap(theta)))


def near_misses(anchor: np.ndarray, x: np.ndarray, y: np.ndarray, theta: np.ndarray,
                distance_sigmas: float, bearing: float) -> np.ndarray:
    """Which poses the landmark's ring misses by a little only: their distance to it agrees
    with the measured one within `distance_sigmas` x its (relative) sigma, and they see it
    within `bearing` (rad) of the measured bearing. Such a pose misfits the landmark by its
    heading (a lag behind a turn) more than by its place, and is corrected beside itself;
    a pose at another distance, or facing elsewhere, may be a kidnapped robot's."""
    lx, ly, dist, seen, dsig, _ = anchor
    ratio = np.log(np.maximum(np.hypot(x - lx, y - ly), 1.0) / dist)
    turn = wrap(np.arctan2(ly - y, lx - x) - theta - seen)
    return (np.abs(ratio) < distance_sigmas * dsig) & (np.abs(turn) < bearing)


def triangulate(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """The pose (x, y, theta) from two landmarks' rows of x, y, distance, bearing (vectorised:
    rows may be (4,) or (n, 4+)).

    The nearer landmark's distance and both bearings fix the farther one's distance along
    its bearing (the triangle with the known baseline; the root nearer its measured distance),
    then the pose is the rigid motion taking both landmarks from the robot frame to the
    field. Better conditioned than two range circles when the landmarks are close together
    (the posts of one goal).
    """
    a, b = np.atleast_2d(first), np.atleast_2d(second)
    swap = (b[:, 2] < a[:, 2])[:, None]
    near, far = np.where(swap, b, a), np.where(swap, a, b)
    r1, b1, r2, b2 = near[:, 2], near[:, 3], far[:, 2], far[:, 3]
    baseline = np.hypot(far[:, 0] - near[:, 0], far[:, 1] - near[:, 1])
    spread = b2 - b1
    along = r1 * np.cos(spread)
    root = np.sqrt(np.maximum(baseline**2 - (r1 * np.sin(spread)) ** 2, 0.0))
    s = np.where(np.abs(along + root - r2) <= np.abs(along - root - r2), along + root, along - root)
    s = np.maximum(s, 0.0)
    # both landmarks in the robot frame, then the rotation and translation to the field
    n1x, n1y = r1 * np.cos(b1), r1 * np.sin(b1)
    n2x, n2y = s * np.cos(b2), s * np.sin(b2)
    theta = (np.arctan2(far[:, 1] - near[:, 1], far[:, 0] - near[:, 0])
             - np.arctan2(n2y - n1y, n2x - n1x))
    c, si = np.cos(theta), np.sin(theta)
    x = near[:, 0] - (c * n1x - si * n1y)
    y = near[:, 1] - (si * n1x + c * n1y)
    out = np.column_stack((x, y, wrap(theta)))
    return out[0] if np.ndim(first) == 1 else out


def triangulated(anchors: np.ndarray, n: int, rng: np.random.Generator, xy_sigma: float = 0.0,
                 theta_sigma: float = 0.0) -> np.ndarray:
    """(n, 3) poses, each triangulated from a random pair of the anchors with their distances
    and bearings redrawn within their noise."""
    k = len(anchors)
    i = rng.integers(0, k, n)
    j = (i + rng.integers(1, k, n)) % k  # any other anchor
    rows = []
    for index in (i, j):
        a = anchors[index]
        dist = a[:, 2] * np.exp(a[:, 4] * rng.standard_normal(n))
        bearing = a[:, 3] + a[:, 5] * rng.standard_normal(n)
        rows.append(np.column_stack((a[:, 0], a[:, 1], dist, bearing)))
    poses = triangulate(rows[0], rows[1])
    poses[:, 0] += xy_sigma * rng.standard_normal(n)
    poses[:, 1] += xy_sigma * rng.standard_normal(n)
    poses[:, 2] = wrap(poses[:, 2] + theta_sigma * rng.standard_normal(n))
    return poses


def sample_from_percepts(anchors: np.ndarray, n: int, rng: np.random.Generator,
                         xy_sigma: float, theta_sigma: float, bounds: tuple[float, float],
                         near: np.ndarray | None = None) -> np.ndarray:
    """n poses consistent with the anchors: triangulated from two or more, a donut around
    one (partly near `near`, as `donut`), none (shape (0, 3)) without any."""
    if len(anchors) >= 2:
        return triangulated(anchors, n, rng, xy_sigma, theta_sigma)
    if len(anchors) == 1:
        return donut(anchors[0], n, rng, xy_sigma, theta_sigma, bounds, near)
    return np.zeros((0, 3))


def _outside(x: np.ndarray, y: np.ndarray, bounds: tuple[float, float]) -> np.ndarray:
    return (np.abs(x) > bounds[0]) | (np.abs(y) > bounds[1])
