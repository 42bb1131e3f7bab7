"""The honest oracle: errors that persist, misses in bursts, confusions at their rates
(statistics of seeded runs; issue #12 item 4)."""

import math
from dataclasses import replace

import numpy as np
import pytest

from spqr.field import FIELD, Color, Pose2D
from spqr.representations.percepts import PostSide
from spqr.sim.oracle import Oracle
from spqr.sim.oracle_config import OracleConfig

PERIOD = 1.0 / 30.0
LEVEL = (0.0, 0.0, 0.0)
ORIGIN = Pose2D()


def exact_with(**changes):
    """The exact oracle with some kinds or rates changed: ball={...} replaces ball fields."""
    base = OracleConfig.exact()
    kinds = {k: replace(getattr(base, k), **v) for k, v in changes.items() if isinstance(v, dict)}
    rates = {k: v for k, v in changes.items() if not isinstance(v, dict)}
    return replace(base, **kinds, **rates)


def run(oracle, frames, ball=(1000.0, 0.0), others=(), teams=(), pose=ORIGIN, head=LEVEL,
        seed=1):
    robots = np.array([(pose.x, pose.y, pose.theta), *others], float).reshape(-1, 3)
    codes = np.array([0, *teams])
    rng = np.random.default_rng(seed)
    return [oracle.perceive(pose, head, ball, robots, codes, rng, observer=0, time=k * PERIOD)
            for k in range(frames)]


def runs_of(flags):
    """Lengths of the runs of True in a sequence."""
    lengths, current = [], 0
    for f in flags:
        if f:
            current += 1
        elif current:
            lengths.append(current)
            current = 0
    return lengths


def test_misses_come_in_bursts_of_the_configured_length_and_share():
    frames = run(Oracle(exact_with(ball={"burst_fraction": 0.2, "burst_length": 0.3})), 4000)
    missed = [not p.ball.seen for p in frames]
    assert np.mean(missed) == pytest.approx(0.2, abs=0.04)
    assert np.mean(runs_of(missed)) * PERIOD == pytest.approx(0.3, rel=0.3)


def test_the_ideal_oracle_misses_frame_by_frame_independently():
    frames = run(Oracle(OracleConfig.ideal()), 3000)
    missed = [not p.ball.seen for p in frames]
    assert 0.05 < np.mean(missed) < 0.25
    assert np.mean(runs_of(missed)) < 1.4  # independent: runs of 1 / (1 - p) frames


def autocorrelation(x, lag):
    x = np.asarray(x) - np.mean(x)
    return float(np.dot(x[:-lag], x[lag:]) / np.dot(x, x))


@pytest.mark.parametrize("tau", [0.3, 0.0])
def test_distance_errors_persist_with_the_configured_time_constant(tau):
    cfg = exact_with(ball={"distance_ratio": 0.1, "correlation_time": tau})
    frames = run(Oracle(cfg), 3000)
    errors = np.log([p.ball.distance / 1000.0 for p in frames])
    assert np.std(errors) == pytest.approx(0.1, rel=0.2)  # the marginal error is unchanged
    lag = 9  # 0.3 s
    expected = math.exp(-lag * PERIOD / tau) if tau else 0.0
    assert autocorrelation(errors, lag) == pytest.approx(expected, abs=0.12)


def test_errors_decorrelate_when_frames_are_far_apart_in_time():
    oracle = Oracle(exact_with(ball={"distance_ratio": 0.1, "correlation_time": 0.3}))
    robots, rng = np.zeros((1, 3)), np.random.default_rng(3)
    errors = [math.log(oracle.perceive(Pose2D(), LEVEL, (1000.0, 0.0), robots, np.array([0]),
                                       rng, 0, time=10.0 * k).ball.distance / 1000.0)
              for k in range(600)]
    assert abs(autocorrelation(errors, 1)) < 0.12


@pytest.mark.parametrize("team, rate", [(0, 0.25), (1, 0.0)])
def test_a_red_jersey_passes_for_the_ball_at_its_rate_a_blue_one_never(team, rate):
    cfg = exact_with(red_as_ball=0.25)
    frames = run(Oracle(cfg), 1200, ball=(-2000.0, 0.0), others=[(900.0, 100.0, 1.0)],
                 teams=[team])
    balls = [p.ball for p in frames if p.ball.seen]
    assert len(balls) / len(frames) == pytest.approx(rate, abs=0.04)
    for b in balls:
        assert b.distance == pytest.approx(math.hypot(900.0, 100.0), rel=1e-6)
        assert 0.0 < b.center_u < 208.0 and b.radius_px > 0


def test_a_white_robot_body_passes_for_a_line_beyond_it_across_the_view():
    cfg = exact_with(robot_as_line=0.5)
    frames = run(Oracle(cfg), 600, ball=(-2000.0, 0.0), others=[(800.0, 0.0, 1.5)], teams=[1])
    truth = run(Oracle(OracleConfig.exact()), 1, ball=(-2000.0, 0.0),
                others=[(800.0, 0.0, 1.5)], teams=[1])[0]
    real = {(s.x1, s.y1) for s in truth.lines.segments}
    false = [s for p in frames for s in p.lines.segments if (s.x1, s.y1) not in real]
    assert len(false) / len(frames) == pytest.approx(0.5, abs=0.07)
    for s in false:
        assert 800.0 < (s.x1 + s.x2) / 2 < 2000.0  # the body's edge projected past the robot
        assert abs(s.x1 - s.x2) < 1.0  # across the line of sight


def looking_at_beacon(k):
    beacon = FIELD.beacons[k]
    pose = Pose2D(beacon.x * 0.3, beacon.y * 0.3, math.atan2(beacon.y * 0.7, beacon.x * 0.7))
    return pose, beacon


def test_a_beacon_passes_for_a_post_of_its_goal_colour_at_its_rate():
    pose, beacon = looking_at_beacon(0)
    cfg = exact_with(beacon_as_goal=0.2)
    frames = run(Oracle(cfg), 1500, ball=(-2900.0, 0.0), pose=pose, head=(0.0, 0.0, 0.15))
    color = beacon.top if beacon.top != Color.PINK else beacon.bottom
    as_post = [p for p in frames if any(q.goal == color and q.side == PostSide.UNKNOWN
                                        for q in p.landmarks.posts)]
    as_beacon = [p for p in frames if p.landmarks.beacons]
    assert len(as_post) / len(frames) == pytest.approx(0.2, abs=0.04)
    assert len(as_beacon) + len(as_post) == len(frames)  # the exact oracle always sees it


def test_honest_default_false_positives_in_random_scenes_stay_near_their_rates():
    """Ghost balls (no ball anywhere near): about the configured per-frame rate."""
    oracle, rng = Oracle(), np.random.default_rng(12)
    robots = np.column_stack([rng.uniform(-2700, 2700, 8), rng.uniform(-1800, 1800, 8),
                              rng.uniform(-math.pi, math.pi, 8)])
    teams = np.arange(8) // 4
    heads = np.column_stack([rng.uniform(-0.6, 0.0, 8), rng.uniform(-1.2, 1.2, 8), np.zeros(8)])
    seen = 0
    for k in range(400):
        frame = oracle.perceive_team(robots, heads, (9000.0, 9000.0), teams, rng, time=k * PERIOD)
        seen += sum(p.ball.seen for p in frame)
    rate = seen / (400 * 8)
    configured = OracleConfig().ball_false_positive_rate
    assert configured * 0.7 <= rate < configured + 0.05
