"""The team ball's fusion: inverse-variance weights around the most certain estimate, with
the estimates outside the gate left out."""

import math

from hypothesis import given
from hypothesis import strategies as st

from spqr.modeling.ball_fusion import BallEstimate, FusionParams, fuse
from spqr.representations.modeling import BALL_MEMORY


def plain_fuse(estimates):
    """The rule read plainly: anchor, gate, weighted mean, youngest age fused."""
    p = FusionParams()
    live = sorted([e for e in estimates if e.age < BALL_MEMORY], key=lambda e: e.sigma)
    if not live:
        return None
    anchor = live[0]
    wx = wy = wsum = 0.0
    age = anchor.age
    for e in live:
        d2 = ((e.x - anchor.x) ** 2 + (e.y - anchor.y) ** 2) / (e.sigma ** 2 + anchor.sigma ** 2)
        if d2 <= p.gate:
            w = 1.0 / e.sigma ** 2
            wx, wy, wsum = wx + w * e.x, wy + w * e.y, wsum + w
            age = min(age, e.age)
    return BallEstimate(wx / wsum, wy / wsum, math.sqrt(1.0 / wsum), age, anchor.player)


estimate = st.builds(BallEstimate, st.floats(-3000, 3000), st.floats(-2000, 2000),
                     st.floats(40.0, 3000.0), st.floats(0.0, 2 * BALL_MEMORY),
                     st.integers(1, 4))


@given(st.lists(estimate, max_size=6))
def test_fuse_is_its_rule_read_plainly_to_the_last_bit(estimates):
    assert fuse(estimates) == plain_fuse(estimates)


def test_a_far_estimate_is_left_out_and_the_anchor_names_the_ball():
    near = [BallEstimate(1000.0, 0.0, 50.0, 0.0, 2), BallEstimate(1040.0, 0.0, 80.0, 0.5, 3)]
    fused = fuse([*near, BallEstimate(-2000.0, 0.0, 60.0, 0.0, 4)])
    assert fused.player == 2 and 1000.0 < fused.x < 1040.0 and fused.age == 0.0
    assert fuse([BallEstimate(0.0, 0.0, 50.0, BALL_MEMORY, 1)]) is None
