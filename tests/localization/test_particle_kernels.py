"""The published cloud's compiled rounding against numpy's, to the last bit."""

from __future__ import annotations

import numpy as np
import pytest

from spqr.localization.particles import rounded_poses


@pytest.mark.parametrize("seed", range(8))
def test_rounded_poses_are_numpys_rounding_of_the_picked_rows(seed):
    rng = np.random.default_rng(seed)
    n = 150
    x, y = rng.normal(0.0, 2000.0, n), rng.normal(0.0, 1500.0, n)
    theta = rng.uniform(-np.pi, np.pi, n)
    x[:4] = [0.0005, -0.0005, 1.0015, -2.5e-4]  # halfway and near-halfway decimals
    y[:4] = [-0.0, 1e-12, 2.0**40 + 0.5, -1234.5675]
    pick = np.linspace(0, n - 1, 50).astype(np.int64)
    pick[:4] = [0, 1, 2, 3]
    plain = np.round(np.column_stack((x[pick], y[pick], theta[pick])), 3)
    assert rounded_poses(x, y, theta, pick).tobytes() == plain.tobytes()
