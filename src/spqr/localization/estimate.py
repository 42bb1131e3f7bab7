"""The pose estimate: weighted mean and covariance of the particles' best cluster.

A weighted mean of a multi-modal cloud lies between the modes, where the robot is not; so
the estimate is the weighted mean of the particles near the particle with the heaviest
neighbourhood (within `radius` mm and one radian of heading), circular in theta.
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
def heaviest_neighbourhood(x: np.ndarray, y: np.ndarray, theta: np.ndarray, w: np.ndarray,
                           radius: float, member: np.ndarray) -> None:
    """member[j] = particle j is within `radius` and HEADING_RADIUS of the particle whose
    such neighbourhood weighs the most."""
    n = x.shape[0]
    c, s = np.cos(theta), np.sin(theta)
    r2, cos_limit = radius * radius, math.cos(HEADING_RADIUS)
    best, best_i = -1.0, 0
    for i in range(n):
        total = 0.0
        for j in range(n):
            dx, dy = x[j] - x[i], y[j] - y[i]
            if dx * dx + dy * dy <= r2 and c[i] * c[j] + s[i] * s[j] > cos_limit:
                total += w[j]
        if total > best:
            best, best_i = total, i
    for j in range(n):
        dx, dy = x[j] - x[best_i], y[j] - y[best_i]
        member[j] = dx * dx + dy * dy <= r2 and c[best_i] * c[j] + s[best_i] * s[j] > cos_limit


@njit(cache=True)
def _moments(x: np.ndarray, y: np.ndarray, theta: np.ndarray, w: np.ndarray,
             member: np.ndarray, cov: np.ndarray) -> tuple[float, float, float, float]:
    """Weighted mean (circular in theta) and covariance (into `cov`) of the members."""
    total = sx = sy = ss = sc = 0.0
    for j in range(x.shape[0]):
        if member[j]:
            total += w[j]
            sx += w[j] * x[j]
            sy += w[j] * y[j]
            ss += w[j] * math.sin(theta[j])
            sc += w[j] * math.cos(theta[j])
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


def best_cluster(particles: ParticleSet, radius: float) -> PoseEstimate:
    """The estimate from the heaviest cluster (see the module docstring); weights must be
    normalised and positive."""
    x, y, th, w = particles.x, particles.y, particles.theta, particles.weight
    member = np.empty(len(x), np.bool_)
    heaviest_neighbourhood(x, y, th, w, radius, member)
    cov = np.empty((3, 3))
    mx, my, mth, total = _moments(x, y, th, w, member, cov)
    return PoseEstimate(mx, my, mth, cov, total)
