"""The centre circle among ground points with one lying far off (a line pixel just below the
horizon projects kilometres away): once a vote grid spanning it, too big to allocate (a
MemoryError that ended a camera match under the 'combined' light in an ablation run)."""

import math

import numpy as np

from spqr.field import FIELD
from spqr.perception.center_circle import find_center_circle


def test_a_far_point_neither_votes_nor_breaks_the_circle():
    a = np.linspace(0.0, 2 * math.pi, 72, endpoint=False)
    r = FIELD.center_circle_radius
    ring = np.column_stack([1200.0 + r * np.cos(a), 150.0 + r * np.sin(a)])
    ground = np.vstack([ring, [[4.0e7, -3.0e7]]])
    distances = np.hypot(ground[:, 0], ground[:, 1])
    centre, on_circle = find_center_circle(ground, distances)
    assert np.allclose(centre, [1200.0, 150.0], atol=15.0)
    assert on_circle.shape == (73,) and on_circle[:72].all() and not on_circle[72]
