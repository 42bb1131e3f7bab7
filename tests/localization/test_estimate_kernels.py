"""The estimate's compiled neighbourhood sums against the plain pairwise loop, to the last bit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spqr.localization.estimate import HEADING_RADIUS, neighbourhood_weights


def pairwise_weights(x: np.ndarray, y: np.ndarray, c: np.ndarray, s: np.ndarray,
                     w: np.ndarray, r2: float, cos_limit: float) -> np.ndarray:
    """The rule read plainly: over the pairs i < j, each adds its weight to the other's sum."""
    weight = w.copy()
    for i in range(len(x)):
        for j in range(i + 1, len(x)):
            dx, dy = x[j] - x[i], y[j] - y[i]
            if dx * dx + dy * dy <= r2 and c[i] * c[j] + s[i] * s[j] > cos_limit:
                weight[i] += w[j]
                weight[j] += w[i]
    return weight


@pytest.mark.parametrize("seed", range(12))
def test_neighbourhood_sums_are_the_pairwise_sums_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 200))
    spread = float(rng.choice([50.0, 400.0, 3000.0]))  # one cluster, a few, all apart
    x, y = rng.normal(0.0, spread, n), rng.normal(0.0, spread, n)
    theta = rng.uniform(-math.pi, math.pi, n) * float(rng.choice([0.1, 1.0]))
    copies = rng.integers(0, n, n // 3)  # resampled sets hold exact copies
    x[copies], y[copies], theta[copies] = x[0], y[0], theta[0]
    w = rng.random(n) ** 4
    w[rng.random(n) < 0.1] = 0.0
    w /= w.sum()
    c, s = np.cos(theta), np.sin(theta)
    r2, cos_limit = 400.0**2, math.cos(HEADING_RADIUS)
    fast = neighbourhood_weights(x, y, c, s, w, r2, cos_limit)
    plain = pairwise_weights(x, y, c, s, w, r2, cos_limit)
    assert fast.tobytes() == plain.tobytes()
