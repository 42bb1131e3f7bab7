"""The estimate's compiled kernels against plain readings of their rules, to the last bit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spqr.localization.estimate import HEADING_RADIUS, cluster_moments, neighbourhood_weights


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


def random_set(seed: int) -> tuple[np.ndarray, ...]:
    """Particles in one tight cluster, a few, or all apart, with exact copies and zero weights."""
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
    return x, y, theta, w


@pytest.mark.parametrize("seed", range(12))
def test_neighbourhood_sums_are_the_pairwise_sums_bit_for_bit(seed):
    x, y, theta, w = random_set(seed)
    c, s = np.cos(theta), np.sin(theta)
    r2, cos_limit = 400.0**2, math.cos(HEADING_RADIUS)
    fast = neighbourhood_weights(x, y, c, s, w, r2, cos_limit)
    plain = pairwise_weights(x, y, c, s, w, r2, cos_limit)
    assert fast.tobytes() == plain.tobytes()


def plain_cluster(x, y, theta, w, radius, previous, keep):
    """The cluster's mean, weight and covariance in plain Python, one particle at a time."""
    n = len(x)
    c, s = [math.cos(t) for t in theta], [math.sin(t) for t in theta]
    r2, cos_limit = radius * radius, math.cos(HEADING_RADIUS)
    weight = pairwise_weights(x, y, np.array(c), np.array(s), w, r2, cos_limit)
    best = max(range(n), key=lambda i: (weight[i], -i))

    def members(cx, cy, cc, cs):
        return [(x[j] - cx) * (x[j] - cx) + (y[j] - cy) * (y[j] - cy) <= r2
                and cc * c[j] + cs * s[j] > cos_limit for j in range(n)]

    member = members(x[best], y[best], c[best], s[best])
    if not math.isnan(previous[0]):
        held_member = members(previous[0], previous[1], math.cos(previous[2]),
                              math.sin(previous[2]))
        held = 0.0
        for j in range(n):
            held += w[j] if held_member[j] else 0.0
        if held > 0.0 and held >= keep * weight[best]:
            member = held_member
    total = sx = sy = ss = sc = 0.0
    for j in range(n):
        if member[j]:
            total, sx, sy = total + w[j], sx + w[j] * x[j], sy + w[j] * y[j]
            ss, sc = ss + w[j] * math.sin(theta[j]), sc + w[j] * math.cos(theta[j])
    mx, my, mth = sx / total, sy / total, math.atan2(ss, sc)
    cov = np.zeros((3, 3))
    for j in range(n):
        if member[j]:
            d = (x[j] - mx, y[j] - my,
                 math.atan2(math.sin(theta[j] - mth), math.cos(theta[j] - mth)))
            for a in range(3):
                for b in range(3):
                    cov[a, b] += w[j] / total * d[a] * d[b]
    return (mx, my, mth, total), cov


@pytest.mark.parametrize("seed", range(12))
def test_cluster_moments_are_the_plain_ones_bit_for_bit(seed):
    x, y, theta, w = random_set(seed)
    rng = np.random.default_rng(1000 + seed)
    k = int(rng.integers(0, len(x)))
    for previous in ((math.nan, 0.0, 0.0), (x[k] + 50.0, y[k], theta[k] + 0.2),
                     (x[k], y[k], theta[k] + 2.5)):
        cov = np.empty((3, 3))
        fast = cluster_moments(x, y, theta, w, 400.0, previous, 0.5, cov)
        plain, plain_cov = plain_cluster(x, y, theta, w, 400.0, previous, 0.5)
        assert np.array(fast).tobytes() == np.array(plain).tobytes()
        assert cov.tobytes() == plain_cov.tobytes()
