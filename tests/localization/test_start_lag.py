"""The body behind the odometry: a walk started from standing is believed to lag the walk
engine's count (MuJoCo's first steps lose ground), a walk under way follows it at once."""

import math

import pytest

from spqr.localization.motion import StartLag

DT = 1 / 30
TURN = (0.0, 0.0, 1.5 * DT)  # the odometry of a 1.5 rad/s turn, per frame


def test_a_turn_from_standing_is_believed_smaller_until_the_body_catches_up():
    lag = StartLag(0.12, 0.52)
    turned = [lag.body(TURN, DT)[2] for _ in range(90)]
    assert turned[0] == pytest.approx(TURN[2] * -math.expm1(-DT / 0.52))
    assert all(a < b for a, b in zip(turned[:20], turned[1:21], strict=True))  # catching up
    # 90 % of the turn after ln(10) x 0.52 s: from then on the odometry's own count
    caught = math.ceil(math.log(10.0) * 0.52 / DT)
    assert all(t == TURN[2] for t in turned[caught + 1:])
    assert 0.4 < sum(turned[:30]) / (30 * TURN[2]) < 0.6  # the first second: about half


def test_stopping_starts_the_lag_again():
    lag = StartLag(0.12, 0.52)
    for _ in range(90):
        lag.body(TURN, DT)
    assert lag.body((0.0, 0.0, 0.0), DT) == (0.0, 0.0, 0.0)
    assert lag.body(TURN, DT)[2] < 0.1 * TURN[2]


def test_without_lags_the_odometry_is_the_body():
    lag = StartLag(0.0, 0.0)
    assert all(lag.body((5.0, -1.0, 0.02), DT) == (5.0, -1.0, 0.02) for _ in range(5))
