"""The pose estimate: weighted mean and covariance of the particles' best cluster.

A weighted mean of a multi-modal cloud lies between the modes, where the robot is not; so
the estimate is the weighted mean of the particles near the particle with the heaviest
neighbourhood (within `radius` mm and one radian of heading), circular in theta. While the
previous estimate's neighbourhood stays nearly as heavy, the estimate stays with it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from spqr.localization.particles import ParticleSet

HEADING_RADIUS = 1.0  # rad: particles facing further away are another hypothesis


@dataclass(frozen=True, slots=True)
class PoseEstimate:
    """Mean pose of the best cluster (mm, rad), its 3x3 covariance (x, y, theta) and the
    fraction of the total weight in the cluster."""

    x: float
    y: float
    theta: float
    covariance: np.ndarray
    weight: float

    @property
    def deviation(self) -> float:
        """1-sigma position spread (mm): the square root of the covariance's largest
        eigenvalue in x, y."""
        xx, xy, yy = self.covariance[0, 0], self.covariance[0, 1], self.covariance[1, 1]
        half = 0.5 * (xx + yy)
        return float(np.sqrt(half + np.sqrt(max(0.25 * (xx - yy) ** 2 + xy * xy, 0.0))))


@njit(cache=True)
def _mark(x: np.ndarray, y: np.ndarray, c: np.ndarray, s: np.ndarray, w: np.ndarray,
          cx: float, cy: float, cc: float, cs: float, r2: float, cos_limit: float,
          member: np.ndarray) -> float:
    """Mark in `member` the particles within sqrt(r2) and acos(cos_limit) of pose (cx, cy,
    heading with cosine cc and sine cs); returns their weight."""
    total = 0.0
    for j in range(x.shape[0]):
        dx, dy = x[j] - cx, y[j] - cy
        member[j] = dx * dx + dy * dy <= r2 and cc * c[j] + cs * s[j] > cos_limit
        if member[j]:
            total += w[j]
    return total


@njit(cache=True)
def neighbourhood_weights(x: np.ndarray, y: np.ndarray, c: np.ndarray, s: np.ndarray,
                          w: np.ndarray, r2: float, cos_limit: float) -> np.ndarray:
    """Each particle's weight plus its neighbours' (within sqrt(r2), and headings of cosine
    c, sine s whose difference has a cosine above `cos_limit`), each sum in the order of the
    particles. Outer loop over the neighbour j, inner over the sums k, without branches
    (adding 0.0 leaves a sum as it is): the compiler runs several k at a time, ~3x faster
    than the loop over pairs i < j, with the same sums to the last bit."""
    weight = w.copy()  # each particle is in its own neighbourhood
    for j in range(x.shape[0]):
        xj, yj, cj, sj, wj = x[j], y[j], c[j], s[j], w[j]
        for k in range(x.shape[0]):
            dx, dy = x[k] - xj, y[k] - yj
            near = (dx * dx + dy * dy <= r2) & (c[k] * cj + s[k] * sj > cos_limit) & (k != j)
            weight[k] += wj if near else 0.0
    return weight


@njit(cache=True)
def heaviest_neighbourhood(x: np.ndarray, y: np.ndarray, c: np.ndarray, s: np.ndarray,
                           w: np.ndarray, radius: float, previous: tuple[float, float, float],
                           keep: float, member: np.ndarray) -> None:
    """member[j] = particle j (headings of cosine c, sine s) is within `radius` and
    HEADING_RADIUS of the particle whose such neighbourhood weighs the most, or of
    `previous` (x, y, theta; NaN x: none) while that one's neighbourhood keeps at least
    `keep` times the most."""
    r2, cos_limit = radius * radius, math.cos(HEADING_RADIUS)
    weight = neighbourhood_weights(x, y, c, s, w, r2, cos_limit)
    best_i = np.argmax(weight)
    if not math.isnan(previous[0]):
        pc, ps = math.cos(previous[2]), math.sin(previous[2])
        held = _mark(x, y, c, s, w, previous[0], previous[1], pc, ps, r2, cos_limit, member)
        if held > 0.0 and held >= keep * weight[best_i]:
            return
    _mark(x, y, c, s, w, x[best_i], y[best_i], c[best_i], s[best_i], r2, cos_limit, member)


@njit(cache=True)
def _moments(x: np.ndarray, y: np.ndarray, theta: np.ndarray, c: np.ndarray, s: np.ndarray,
             w: np.ndarray, member: np.ndarray, cov: np.ndarray
             ) -> tuple[float, float, float, float]:
    """Weighted mean (circular in theta) and covariance (into `cov`) of the members."""
    total = sx = sy = ss = sc = 0.0
    for j in range(x.shape[0]):
        if member[j]:
            total += w[j]
            sx += w[j] * x[j]
            sy += w[j] * y[j]
            ss += w[j] * s[j]
            sc += w[j] * c[j]
    mx, my, mth = sx / total, sy / total, math.atan2(ss, sc)
    cov[:, :] = 0.0
    d = np.empty(3)
    for j in range(x.shape[0]):
        if member[j]:
            d[0], d[1] = x[j] - mx, y[j] - my
            d[2] = math.atan2(math.sin(theta[j] - mth), math.cos(theta[j] - mth))
            for a in range(3):
                for b in range(3):
                    cov[a, b] += w[j] / total * d[a] * d[b]
    return mx, my, mth, total


@njit(cache=True)
def cluster_moments(x: np.ndarray, y: np.ndarray, theta: np.ndarray, w: np.ndarray,
                    radius: float, previous: tuple[float, float, float], keep: float,
                    cov: np.ndarray) -> tuple[float, float, float, float]:
    """Mean x, y, theta and weight of the cluster `heaviest_neighbourhood` picks, its
    covariance into `cov`: one compiled call, the headings' cosines and sines taken once
    for both (the same values `math.cos` and `math.sin` give one by one)."""
    c, s = np.cos(theta), np.sin(theta)
    member = np.empty(x.shape[0], np.bool_)
    heaviest_neighbourhood(x, y, c, s, w, radius, previous, keep, member)
    return _moments(x, y, theta, c, s, w, member, cov)


NO_PREVIOUS = (math.nan, 0.0, 0.0)


def best_cluster(particles: ParticleSet, radius: float, previous: PoseEstimate | None = None,
                 keep: float = 0.5) -> PoseEstimate:
    """The estimate from the heaviest cluster (see the module docstring), or from the cluster
    around the `previous` estimate while it keeps `keep` of the heaviest one's weight (the
    estimate does not jump between near-equal hypotheses). Weights normalised, positive."""
    prev = NO_PREVIOUS if previous is None else (previous.x, previous.y, previous.theta)
    cov = np.empty((3, 3))
    mx, my, mth, total = cluster_moments(particles.x, particles.y, particles.theta,
                                         particles.weight, radius, prev, keep, cov)
    return PoseEstimate(mx, my, mth, cov, total)
