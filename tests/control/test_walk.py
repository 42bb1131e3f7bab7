"""Walk engine: limits over any request, smooth speed changes, odometry, gait configs."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spqr.control import joint
from spqr.control.errors import GaitConfigError
from spqr.control.gait import load_gait, load_gaits
from spqr.control.locus import locus, trapezoid
from spqr.control.walk import WalkEngine, WalkRequest, stance

GAITS = load_gaits()
requests = st.builds(WalkRequest, st.floats(-600, 600), st.floats(-400, 400), st.floats(-4, 4))


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(sorted(GAITS)), requests, requests)
def test_no_generated_trajectory_leaves_the_joint_ranges(name, first, second):
    engine = WalkEngine(GAITS[name])
    frames = np.concatenate([engine.trajectory(first, 1.0), engine.trajectory(second, 1.0)])
    assert joint.within_limits(frames)


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(sorted(GAITS)), requests)
def test_rate_limited_commands_respect_the_servo_speed_limits(name, request):
    engine = WalkEngine(GAITS[name])
    limiter = joint.RateLimiter(stance(GAITS[name]))
    frames = np.array([limiter(f) for f in engine.trajectory(request, 1.0)])
    assert np.all(joint.speeds(frames) <= joint.MAX_SPEED + 1e-9)


def test_requests_beyond_the_envelope_are_scaled_down_together():
    gait = GAITS["normal"]
    r = WalkRequest(10_000, 10_000, 0).clipped(gait)
    assert math.hypot(r.vx / gait.max_forward, r.vy / gait.max_side) == pytest.approx(1.0)
    assert r.vx / r.vy == pytest.approx(1.0)


def test_speed_changes_are_bounded_by_the_gait_accelerations():
    gait = GAITS["normal"]
    engine = WalkEngine(gait)
    seen = []
    for _ in range(100):
        engine.step(WalkRequest(gait.max_forward, 0, 0))
        seen.append(engine.velocity[0])
    steps = np.diff(seen)
    assert np.max(steps) <= gait.accel_forward * engine.dt + 1e-9
    assert seen[-1] == pytest.approx(gait.max_forward)


def test_odometry_integrates_the_executed_velocity():
    engine = WalkEngine(GAITS["normal"])
    engine.trajectory(WalkRequest(200, 0, 0), 2.0)
    ramp = 200 / GAITS["normal"].accel_forward
    expected = 200 * (2.0 - ramp) + 0.5 * 200 * ramp
    assert engine.odometry.x == pytest.approx(expected, rel=0.02)
    assert engine.odometry.y == pytest.approx(0.0)


def test_odometry_of_a_turn_on_the_spot_stays_at_the_origin():
    engine = WalkEngine(GAITS["normal"])
    engine.trajectory(WalkRequest(0, 0, 1.0), 1.0)
    assert engine.odometry.theta > 0.7
    assert abs(engine.odometry.x) < 1e-9 and abs(engine.odometry.y) < 1e-9


def test_stopping_settles_on_the_stance_without_a_jump():
    gait = GAITS["normal"]
    engine = WalkEngine(gait)
    walking = engine.trajectory(WalkRequest(300, 0, 0), 1.0)
    stopping = np.array([engine.step(WalkRequest(), walking=False) for _ in range(150)])
    frames = np.concatenate([walking, stopping])
    walk_step = np.max(np.abs(np.diff(walking, axis=0)))
    assert np.max(np.abs(np.diff(frames[len(walking) - 1:], axis=0))) <= walk_step + 1e-9
    assert np.allclose(frames[-1], stance(gait), atol=1e-6)


def test_diagonal_legs_swing_together_in_the_trot():
    gait = GAITS["normal"]
    lf, _ = locus(np.linspace(0, 1, 50) + gait.phase_lf, gait.duty, gait.locus, 0.3)
    rh, _ = locus(np.linspace(0, 1, 50) + gait.phase_rh, gait.duty, gait.locus, 0.3)
    assert np.allclose(lf, rh)


def test_trapezoid_goes_from_zero_to_one_continuously():
    s = np.linspace(0, 1, 1001)
    x = trapezoid(s, 0.3)
    assert x[0] == pytest.approx(0) and x[-1] == pytest.approx(1)
    assert np.max(np.abs(np.diff(x))) < 2.0 / 1000


def test_goalkeeper_front_paws_are_wider_and_lower_than_normal():
    normal, keeper = GAITS["normal"], GAITS["goalkeeper"]
    assert keeper.front_side > normal.front_side
    assert keeper.height_front < normal.height_front


def test_unknown_gait_names_the_known_ones():
    with pytest.raises(GaitConfigError, match="goalkeeper"):
        load_gait("sprint")


def test_unknown_key_in_a_gait_table_is_named(tmp_path):
    path = tmp_path / "motion.toml"
    path.write_text("[gait.fast]\nstep_frequncy = 3.0\n")
    with pytest.raises(GaitConfigError, match="step_frequncy"):
        load_gaits(path)


def test_an_overreaching_gait_is_held_inside_the_joint_ranges():
    wild = GAITS["normal"].replace(stride_gain=3.0, max_forward=900.0, max_turn=5.0)
    engine = WalkEngine(wild)
    frames = np.concatenate([engine.trajectory(WalkRequest(900, 0, 0), 1.0),
                             engine.trajectory(WalkRequest(0, 0, 5.0), 1.0)])
    assert joint.within_limits(frames)
