"""Low-variance (systematic) resampling: one random offset, N evenly spaced pointers."""

from __future__ import annotations

import numpy as np
from numba import njit

from spqr.localization.particles import ParticleSet


def low_variance_indices(weight: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Indices of the particles drawn (Thrun, Burgard, Fox, Probabilistic Robotics, table 4.4):
    a particle of weight w is drawn floor(N w) or ceil(N w) times."""
    return _systematic(weight, rng.random())


@njit(cache=True)
def _systematic(weight: np.ndarray, offset: float) -> np.ndarray:
    """The particle under each pointer (offset + i) / N of the cumulative weights, in one
    compiled pass: the numpy steps (pointers, `cumsum`, `searchsorted` to the right, clipped
    to the last particle) cost ~5 µs each, and this gives their very indices (the cumulative
    sum in order, numpy's binary search step for step, unsorted sums included)."""
    n = weight.shape[0]
    cumulative = np.empty(n)
    total = 0.0
    for i in range(n):
        total += weight[i]
        cumulative[i] = total
    cumulative[-1] = 1.0  # guard against round-off leaving the last pointer past the end
    index = np.empty(n, np.int64)
    low = 0  # the pointers rise, so each search starts where the last one ended, as numpy's
    for i in range(n):
        key = (offset + i) / n
        high = n
        while low < high:
            mid = low + ((high - low) >> 1)
            if not _less(key, cumulative[mid]):
                low = mid + 1
            else:
                high = mid
        index[i] = min(low, n - 1)
    return index


@njit(cache=True, inline="always")
def _less(a: float, b: float) -> bool:
    """numpy's sort order of floats: NaN after everything."""
    return a < b or (b != b and a == a)


def resample(particles: ParticleSet, rng: np.random.Generator) -> None:
    """Redraw the set by weight; afterwards every particle weighs 1/N."""
    index = low_variance_indices(particles.weight, rng)
    particles.x, particles.y = particles.x[index], particles.y[index]
    particles.theta = particles.theta[index]
    particles.weight = np.full(len(index), 1.0 / len(index))
