"""Low-variance (systematic) resampling: one random offset, N evenly spaced pointers."""

from __future__ import annotations

import numpy as np

from spqr.localization.particles import ParticleSet


def low_variance_indices(weight: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Indices of the particles drawn (Thrun, Burgard, Fox, Probabilistic Robotics, table 4.4):
    a particle of weight w is drawn floor(N w) or ceil(N w) times."""
    n = len(weight)
    pointers = (rng.random() + np.arange(n)) / n
    cumulative = np.cumsum(weight)
    cumulative[-1] = 1.0  # guard against round-off leaving the last pointer past the end
    return np.searchsorted(cumulative, pointers, side="right").clip(0, n - 1)


def resample(particles: ParticleSet, rng: np.random.Generator) -> None:
    """Redraw the set by weight; afterwards every particle weighs 1/N."""
    index = low_variance_indices(particles.weight, rng)
    particles.x, particles.y = particles.x[index], particles.y[index]
    particles.theta = particles.theta[index]
    particles.weight = np.full(len(index), 1.0 / len(index))
