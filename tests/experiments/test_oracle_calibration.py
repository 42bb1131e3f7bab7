"""The oracle's default rates are the ones fitted to the camera measurement (issue #12 item
4): the committed calibration is what the committed measurement gives, and the fit and the
measurement's bookkeeping do what their docs say."""

import math
from dataclasses import replace

import numpy as np
import pytest

from spqr.core.config import load_toml
from spqr.experiments import oracle_calibration as oc
from spqr.experiments.oracle_measure import BURST_MIN, Measurement
from spqr.field import Pose2D
from spqr.representations.percepts import BallPercept, Percepts
from spqr.sim.oracle import Oracle
from spqr.sim.oracle_config import KINDS, OracleConfig


def test_the_committed_calibration_is_what_the_committed_measurement_gives():
    measured, committed = load_toml(oc.MEASURED), load_toml(oc.CALIBRATION)["oracle"]
    assert oc.fit(measured) == committed
    header = oc.CALIBRATION.read_text().splitlines()[:3]
    seeds = ", ".join(map(str, measured["run"]["seeds"]))
    assert any(oc.COMMAND in line for line in header)
    assert any(f"seeds {seeds}" in line for line in header)


def test_the_default_oracle_is_the_calibrated_one():
    fitted = OracleConfig.from_table(oc.fit(load_toml(oc.MEASURED)), "fit")
    assert OracleConfig() == fitted
    for kind in KINDS:  # the ranges are structural, not measured
        assert getattr(OracleConfig(), kind).max_range == getattr(OracleConfig.ideal(),
                                                                   kind).max_range


def test_the_miss_line_goes_through_linear_band_rates():
    bands = (np.arange(8) + 0.5) / 8
    visible = [1000] * 8
    detected = [round(1000 * (1 - (0.1 + 0.4 * r))) for r in bands]
    near, far = oc.miss_line(visible, detected)
    assert (near, far) == (pytest.approx(0.1, abs=0.005), pytest.approx(0.5, abs=0.005))


def test_the_time_constant_comes_from_the_lag_correlation_and_none_when_anticorrelated():
    base = {"visible": [10] * 8, "detected": [9] * 8, "burst_frames": 0, "bursts": 0,
            "distance_sigma": 0.05, "bearing_sigma": 0.01, "distance_outlier_share": 0.0,
            "bearing_outlier_share": 0.0, "distance_outlier_rms": 0.0,
            "bearing_outlier_rms": 0.0}
    tau = oc.fit_kind(base | {"lag_correlation": math.exp(-1.0)})["correlation_time"]
    assert tau == pytest.approx(0.1, rel=1e-3)  # LAG = 3 frames = 0.1 s at e^-1
    assert oc.fit_kind(base | {"lag_correlation": -0.4})["correlation_time"] == 0.0


def ball(distance, bearing=0.0):
    return Percepts(ball=BallPercept(True, distance, bearing, distance, 0.0))


def test_a_long_run_of_misses_is_a_burst_a_short_one_single_misses_and_ghosts_count():
    m, pose, nothing = Measurement(OracleConfig()), Pose2D(), Percepts()
    seen = [True] * 5 + [False] * BURST_MIN + [True] * 3 + [False] + [True] * 2
    for k, hit in enumerate(seen):
        m.frame(0, k, pose, ball(1010.0) if hit else nothing, ball(1000.0), {}, (1000.0, 0.0))
    m.frame(0, len(seen), pose, ball(500.0, 1.0), nothing, {}, (1000.0, 0.0))  # a ghost
    m.frame(0, len(seen) + 1, pose, ball(1000.0), nothing, {}, (1000.0, 0.0))  # beyond range
    table = m.table()
    assert table["ball"]["bursts"] == 1 and table["ball"]["burst_frames"] == BURST_MIN
    assert sum(table["ball"]["visible"]) == len(seen) - BURST_MIN
    assert sum(table["ball"]["detected"]) == seen.count(True)
    assert table["ball"]["distance_bias"] == pytest.approx(math.log(1.01))
    assert table["counts"]["ghost_balls"] == 1 and table["counts"]["frames_without_ball"] == 2


def test_tail_draws_come_at_the_outlier_share_with_the_tail_sigma():
    exact = OracleConfig.exact()
    cfg = replace(exact, ball=replace(exact.ball, distance_ratio=0.02, outlier_share=0.2,
                                      outlier_distance_ratio=0.3))
    oracle, rng = Oracle(cfg), np.random.default_rng(4)
    robots = np.zeros((1, 3))
    errors = np.log([oracle.perceive((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (1000.0, 0.0), robots,
                                     np.zeros(1, np.int64), rng, observer=0).ball.distance
                     / 1000.0 for _ in range(3000)])
    tail = np.abs(errors) > 4 * 0.02
    assert tail.mean() == pytest.approx(0.2 * 0.79, abs=0.03)  # P(|z| > 0.27) of the tail
    assert np.sqrt(np.mean(errors[tail] ** 2)) == pytest.approx(0.33, rel=0.15)
