"""Low-variance resampling draws each particle floor(N w) or ceil(N w) times, and its compiled
pass gives the indices of the numpy steps it replaced."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from spqr.localization.particles import ParticleSet
from spqr.localization.resampling import _systematic, low_variance_indices, resample


@given(st.lists(st.floats(0.0, 1.0), min_size=1, max_size=200).filter(lambda w: sum(w) > 1e-6),
       st.integers(0, 2**32 - 1))
def test_each_particle_is_drawn_floor_or_ceil_of_its_share(weights, seed):
    w = np.array(weights) / np.sum(weights)
    counts = np.bincount(low_variance_indices(w, np.random.default_rng(seed)), minlength=len(w))
    assert counts.sum() == len(w)
    share = len(w) * w
    assert np.all(counts >= np.floor(share - 1e-9)) and np.all(counts <= np.ceil(share + 1e-9))


def test_after_resampling_every_particle_weighs_the_same():
    p = ParticleSet.from_poses(np.arange(30.0).reshape(10, 3))
    p.weight = np.array([0.0] * 9 + [1.0])
    resample(p, np.random.default_rng(0))
    np.testing.assert_allclose(p.weight, 0.1)
    np.testing.assert_allclose(p.x, 27.0)


def numpy_indices(weight: np.ndarray, offset: float) -> np.ndarray:
    """The draw in numpy steps: pointers, cumulative sum, search to the right, clipped."""
    n = len(weight)
    pointers = (offset + np.arange(n)) / n
    cumulative = np.cumsum(weight)
    cumulative[-1] = 1.0
    return np.searchsorted(cumulative, pointers, side="right").clip(0, n - 1)


@pytest.mark.parametrize("seed", range(40))
def test_the_compiled_draw_gives_the_numpy_steps_indices(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 300))
    w = rng.random(n) ** float(rng.choice([1.0, 8.0]))
    w[rng.random(n) < 0.2] = 0.0
    if w.sum() == 0.0:
        w[0] = 1.0
    w /= w.sum() * float(rng.choice([1.0, 1.0, 0.999, 0.5]))  # sums past 1 before the end too
    if seed % 10 == 9:
        w[rng.integers(0, n)] = np.nan
    for offset in (rng.random(), 0.0, 1.0 - 2.0**-53):
        assert np.array_equal(_systematic(w, offset), numpy_indices(w, offset))
