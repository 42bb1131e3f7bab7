"""Low-variance resampling draws each particle floor(N w) or ceil(N w) times."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from spqr.localization.particles import ParticleSet
from spqr.localization.resampling import low_variance_indices, resample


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
