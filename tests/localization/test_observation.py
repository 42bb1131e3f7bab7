"""Observation models: the likelihood of exact percepts peaks at the pose they were taken from."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracle_views import perceive

from spqr.localization.field_map import field_map
from spqr.localization.filter import MonteCarloFilter
from spqr.localization.observation import likelihoods, likelihoods_reference, off_carpet
from spqr.localization.params import MclParams
from spqr.localization.particles import ParticleSet
from spqr.localization.percepts import NO_LINES, NO_MARKS, Observations, observations
from spqr.sim.oracle import Oracle

FIELD = field_map(False)
NOISY = Oracle()  # module level: hypothesis runs a test many times with one set of fixtures
# poses with a rich view: towards a beacon, a goal, along lines
VIEWS = [(0.0, 0.0, 0.0), (-1200.0, 600.0, 1.68), (1500.0, -900.0, -1.71), (-2000.0, -1200.0, 2.1)]


def likelihood_at(obs: Observations, poses: np.ndarray) -> np.ndarray:
    f = MonteCarloFilter(MclParams(), np.random.default_rng(0))
    return f.likelihood(obs, FIELD, ParticleSet.from_poses(poses)).copy()


def around(pose, dxy: float, dth: float) -> np.ndarray:
    """The pose and its 26 neighbours at +-dxy, +-dth."""
    x, y, th = pose
    return np.array([(x + i * dxy, y + j * dxy, th + k * dth)
                     for i in (0, -1, 1) for j in (0, -1, 1) for k in (0, -1, 1)])


def only(obs: Observations, marks: bool = True, lines: bool = True) -> Observations:
    return Observations(obs.marks if marks else NO_MARKS, obs.lines if lines else NO_LINES,
                        obs.anchors)


@pytest.mark.parametrize("pose", VIEWS)
def test_the_likelihood_of_exact_percepts_peaks_at_the_true_pose(pose, exact_oracle):
    obs = perceive(pose, exact_oracle, np.random.default_rng(1))
    assert obs.count >= 2
    values = likelihood_at(obs, around(pose, 250.0, 0.25))
    assert np.argmax(values) == 0 and values[0] > 1.5 * np.max(values[1:])


@pytest.mark.parametrize("pose", VIEWS)
def test_landmarks_alone_peak_at_the_true_pose(pose, exact_oracle):
    obs = only(perceive(pose, exact_oracle, np.random.default_rng(1)), lines=False)
    if obs.count == 0:
        pytest.skip("no landmark in view")
    values = likelihood_at(obs, around(pose, 200.0, 0.2))
    assert np.argmax(values) == 0


def test_lines_alone_peak_at_the_true_pose(exact_oracle):
    pose = (-1800.0, 300.0, math.pi)  # facing the own goal line and penalty area
    obs = only(perceive(pose, exact_oracle, np.random.default_rng(1), head=(-0.6, 0.0, 0.0)),
               marks=False)
    assert len(obs.lines) >= 1
    values = likelihood_at(obs, around(pose, 100.0, 0.1))
    assert np.argmax(values) == 0


def test_a_beacon_seen_from_the_wrong_side_of_the_field_is_unlikely(exact_oracle):
    pose = (1000.0, 800.0, 1.2)
    obs = only(perceive(pose, exact_oracle, np.random.default_rng(1)), lines=False)
    assert len(obs.marks)
    mirrored = (-pose[0], -pose[1], pose[2] + math.pi)
    right, wrong = likelihood_at(obs, np.array([pose, mirrored]))
    assert right > 10.0 * wrong


def test_a_line_through_the_robot_matches_whichever_way_its_normal_points():
    # the halfway line (x = 0) under a robot facing along it (+y): the robot's own x axis
    pose = np.array([(0.0, 0.0, math.pi / 2)])
    for theta, rho in ((math.pi / 2, 0.0), (-math.pi / 2, 0.0), (math.pi / 2, 1.0),
                       (-math.pi / 2, 1.0)):
        obs = Observations(NO_MARKS, np.array([(theta, rho, 300.0, 0.0, 0.12, 120.0)]), np.zeros((0, 6)))
        assert likelihood_at(obs, pose)[0] > 0.99


@given(st.lists(st.tuples(st.floats(-3000, 3000), st.floats(-2000, 2000), st.floats(-4, 4)),
                min_size=1, max_size=40),
       st.sampled_from(VIEWS), st.sampled_from((0.0, 0.2)), st.sampled_from((0.0, 300.0)))
def test_the_compiled_kernel_computes_the_numpy_reference(poses, view, distance_floor,
                                                          range_floor):
    obs = perceive(view, NOISY, np.random.default_rng(3))
    p = np.array(poses)
    model = np.array([250.0, 0.05, distance_floor, range_floor])  # gate, floors, range floor
    out = np.empty(len(p))
    likelihoods(p[:, 0], p[:, 1], p[:, 2], obs.marks, obs.lines, FIELD.lines, model, out)
    expected = likelihoods_reference(p[:, 0], p[:, 1], p[:, 2], obs.marks, obs.lines,
                                     FIELD.lines, model)
    np.testing.assert_allclose(out, expected, rtol=1e-9, atol=1e-300)


def test_a_post_whose_side_perception_swapped_still_fits_at_the_swap_odds():
    """A post reported as the left post that is the right one: trusted (post_side_swap 0)
    the true pose gets the outlier floor; with the measured swap share it gets the swap
    odds, and a correct report still beats a swapped one there."""
    from dataclasses import replace

    from spqr.field import Color
    from spqr.representations.percepts import GoalPostPercept, LandmarkPercept, LinePercept, PostSide

    pose = (0.0, 0.0, 0.0)  # the skyblue goal (team frame: at +x) ahead, 2.7 m
    (rx, ry) = FIELD.posts[(Color.SKYBLUE, PostSide.RIGHT)]
    distance, bearing = math.hypot(rx, ry), math.atan2(ry, rx)
    seen = {side: LandmarkPercept(posts=[GoalPostPercept(Color.SKYBLUE, side, distance, bearing,
                                                         1.0)])
            for side in (PostSide.LEFT, PostSide.RIGHT)}
    sharp = replace(MclParams(), post_bearing_sigma=0.03)  # the other post 0.3 rad off: 10 sigma
    trusting, swapping = replace(sharp, post_side_swap=0.0), replace(sharp, post_side_swap=0.1)
    f = MonteCarloFilter(trusting, np.random.default_rng(0))
    at = ParticleSet.from_poses(np.array([pose]))

    def value(side, params):
        return float(f.likelihood(observations(seen[side], LinePercept(), FIELD, params), FIELD,
                                  at)[0])

    assert value(PostSide.LEFT, trusting) == pytest.approx(MclParams().outlier, rel=0.05)
    swapped = value(PostSide.LEFT, swapping)
    assert swapped == pytest.approx(0.1 / 0.9, rel=0.2)
    assert value(PostSide.RIGHT, swapping) > 5.0 * swapped


def test_a_misread_distance_keeps_the_poses_its_bearing_fits_likely():
    """A beacon read 40 % too far (cut by the image border) from the true pose: its bearing
    still fits there, so the true pose keeps the distance floor (`distance_outlier`) and
    stays far likelier than a pose the bearing does not fit; with no floor of its own the
    distance error alone drops the true pose to the outlier floor."""
    from spqr.representations.percepts import BeaconPercept, LandmarkPercept, LinePercept

    pose, wrong = (0.0, 0.0, 0.0), (0.0, 0.0, 0.5)  # the same place, the bearing 0.5 rad off
    name, (bx, by) = next(iter(FIELD.beacons.items()))
    seen = LandmarkPercept(beacons=[BeaconPercept(name, None, None, 1.4 * math.hypot(bx, by),
                                                  math.atan2(by, bx), 1.0)])
    obs = observations(seen, LinePercept(), FIELD, MclParams())
    right, off = likelihood_at(obs, np.array([pose, wrong]))
    assert right == pytest.approx(MclParams().distance_outlier, rel=0.1)
    assert right > 10.0 * off
    f = MonteCarloFilter(MclParams(distance_outlier=0.0), np.random.default_rng(0))
    no_floor = f.likelihood(obs, FIELD, ParticleSet.from_poses(np.array([pose])))[0]
    assert no_floor == pytest.approx(MclParams().outlier, rel=0.05)


def test_a_line_seen_nearer_than_it_is_favours_poses_that_expect_it_farther():
    """The halfway line 1.5 m ahead: a particle 200 mm behind (expecting it at 1.7 m) is
    likelier than one 200 mm ahead (1.3 m) with the relative rho residual, as a pitched
    camera's error grows with the range; the absolute residual weighs both alike; the true
    pose stays the likeliest."""
    from dataclasses import replace

    line = np.array([(0.0, 1500.0, 1500.0, 0.0, 0.12, 120.0)])
    obs = Observations(NO_MARKS, line, np.zeros((0, 6)))
    poses = np.array([(-1500.0, 0.0, 0.0), (-1700.0, 0.0, 0.0), (-1300.0, 0.0, 0.0)])

    def values(floor: float) -> np.ndarray:
        f = MonteCarloFilter(replace(MclParams(), line_range_floor=floor), np.random.default_rng(0))
        return f.likelihood(obs, FIELD, ParticleSet.from_poses(poses)).copy()

    true, behind, ahead = values(300.0)
    assert true > behind > 1.2 * ahead
    true, behind, ahead = values(0.0)
    assert true > behind and behind == pytest.approx(ahead)



@pytest.mark.parametrize("seed", range(8))
def test_the_off_carpet_factor_is_the_numpy_one_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    x, y = rng.normal(0.0, 2500.0, 300), rng.normal(0.0, 1800.0, 300)
    x[:5] = [FIELD.carpet_x, -FIELD.carpet_x, np.nextafter(FIELD.carpet_x, np.inf), 0.0, np.nan]
    likely = rng.random(300) ** 6
    plain = likely * np.where((np.abs(x) > FIELD.carpet_x) | (np.abs(y) > FIELD.carpet_y),
                              0.01, 1.0)
    off_carpet(x, y, FIELD.carpet_x, FIELD.carpet_y, likely)
    assert likely.tobytes() == plain.tobytes()
