"""Sensor resetting: poses sampled from the percepts are where the percepts say."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from oracle_views import perceive

from spqr.localization.field_map import field_map
from spqr.localization.params import MclParams
from spqr.localization.particles import wrap
from spqr.localization.percepts import NO_LINES, observations
from spqr.localization.resetting import (
    donut,
    near_misses,
    sample_from_percepts,
    triangulate,
    triangulated,
)
from spqr.representations.percepts import (
    GoalPercept,
    GoalPostPercept,
    LandmarkPercept,
    LinePercept,
)

FIELD = field_map(False)
BEACONS = list(FIELD.beacons.values())


def sighting(pose, landmark):
    """(x, y, distance, bearing) of a landmark seen exactly from pose."""
    x, y, th = pose
    dx, dy = landmark[0] - x, landmark[1] - y
    return np.array([landmark[0], landmark[1], math.hypot(dx, dy),
                     math.atan2(dy, dx) - th])


poses = st.tuples(st.floats(-2700, 2700), st.floats(-1800, 1800), st.floats(-math.pi, math.pi))


@given(poses, st.sampled_from([(0, 1), (0, 2), (1, 3), (2, 3), (0, 3), (1, 2)]))
def test_two_beacons_triangulate_the_pose(pose, pair):
    a, b = (sighting(pose, BEACONS[k]) for k in pair)
    x, y, th = triangulate(a, b)
    assert math.hypot(x - pose[0], y - pose[1]) < 1e-6 * 1e3
    assert abs(wrap(np.array(th - pose[2]))) < 1e-6


def test_a_beacon_and_a_goal_post_triangulate_the_pose():
    pose = (900.0, -300.0, 0.4)
    post = FIELD.posts[next(k for k in FIELD.posts if k[0].value == "skyblue")]
    found = triangulate(sighting(pose, BEACONS[0]), sighting(pose, post))
    np.testing.assert_allclose(found, pose, atol=1e-6)


def test_noisy_triangulation_scatters_around_the_pose():
    pose = (-500.0, 700.0, 2.0)
    rows = [np.concatenate((sighting(pose, BEACONS[k]), (0.05, 0.02))) for k in (0, 2, 3)]
    samples = triangulated(np.array(rows), 400, np.random.default_rng(4))
    assert np.hypot(*(np.median(samples[:, :2], axis=0) - pose[:2])) < 100.0
    assert abs(wrap(np.median(samples[:, 2]) - pose[2])) < 0.05


def test_donut_samples_lie_on_the_ring_and_face_the_landmark():
    anchor = np.array([1350.0, 1950.0, 1500.0, 0.3, 0.0, 0.0])  # exact distance and bearing
    samples = donut(anchor, 300, np.random.default_rng(5))
    distance = np.hypot(samples[:, 0] - 1350.0, samples[:, 1] - 1950.0)
    np.testing.assert_allclose(distance, 1500.0, rtol=1e-9)
    bearing = np.arctan2(1950.0 - samples[:, 1], 1350.0 - samples[:, 0]) - samples[:, 2]
    np.testing.assert_allclose(wrap(bearing - 0.3), 0.0, atol=1e-9)
    # all around the beacon, not one side only
    phi = np.arctan2(samples[:, 1] - 1950.0, samples[:, 0] - 1350.0)
    assert np.ptp(phi) > 5.0


def test_donut_samples_stay_on_the_carpet_when_they_can():
    anchor = np.array([1350.0, 1950.0, 1500.0, 0.3, 0.1, 0.02])
    samples = donut(anchor, 300, np.random.default_rng(6), bounds=(FIELD.carpet_x, FIELD.carpet_y))
    off = (np.abs(samples[:, 0]) > FIELD.carpet_x + 300) | (np.abs(samples[:, 1]) > FIELD.carpet_y + 300)
    assert off.mean() < 0.05


def test_percepts_with_one_landmark_give_a_donut_with_two_a_triangulation(exact_oracle):
    rng = np.random.default_rng(7)
    one = perceive((1000.0, 800.0, 1.2), exact_oracle, rng)
    assert len(one.anchors) == 1
    ring = sample_from_percepts(one.anchors, 200, rng, 0.0, 0.0, (3000.0, 2000.0))
    spread = np.hypot(ring[:, 0] - 1000.0, ring[:, 1] - 800.0)
    assert spread.max() > 1000.0  # a ring, not a point
    pose = (0.0, 0.0, 0.0)  # both posts of the skyblue goal in view
    trusted = dataclasses.replace(MclParams(), post_side_swap=0.0)
    two = perceive(pose, exact_oracle, rng, params=trusted)
    assert len(two.anchors) >= 2
    # posts whose side perception may swap (the fitted default) are no anchors
    assert MclParams().post_side_swap > 0.0 and len(perceive(pose, exact_oracle, rng).anchors) == 0
    exact = two.anchors.copy()
    exact[:, 4:] = 0.0  # no distance and bearing noise on the samples
    fix = sample_from_percepts(exact, 50, rng, 0.0, 0.0, (3000.0, 2000.0))
    np.testing.assert_allclose(fix[:, :2], 0.0, atol=1e-6)


def test_no_landmark_no_samples():
    assert sample_from_percepts(np.zeros((0, 6)), 10, np.random.default_rng(0), 1.0, 1.0,
                                (3000.0, 2000.0)).shape == (0, 3)


def confident_elsewhere(params):
    """A filter whose whole cloud sits 1.5 m off a robot at (1000, 800, 1.2)."""
    from spqr.localization.filter import MonteCarloFilter

    f = MonteCarloFilter(params, np.random.default_rng(3))
    f.reset(np.tile([-500.0, 800.0, 1.2], (params.particles, 1)))
    return f


def test_one_landmark_re_seeds_a_donut_only_once_the_filter_is_lost(exact_oracle):
    """A single beacon that the cloud explains badly is one frame's evidence of a ring of
    poses, not of a pose: unless the filter is lost it replaces nothing (`donut_fraction`);
    lost, it re-seeds the ring."""
    one = perceive((1000.0, 800.0, 1.2), exact_oracle, np.random.default_rng(7))
    assert len(one.anchors) == 1
    for share, replaced in ((0.0, 0), (1.0, 66)):  # 1.0: the ring on every bad frame
        f = confident_elsewhere(MclParams(donut_fraction=share))
        f.w_slow, f.w_fast = 0.9, 0.3  # explaining its percepts worse lately, not lost
        assert f.correct(one, FIELD).replaced == replaced and not f.lost
    f = confident_elsewhere(MclParams())
    f.w_slow, f.w_fast = 0.9, 0.01  # lost: the ring is all it has
    assert f.lost and f.correct(one, FIELD).replaced > 0


def test_one_frame_that_the_cloud_does_not_explain_leaves_the_estimate_where_it_was(
        exact_oracle):
    """A lost filter that sees one beacon its cloud does not explain re-seeds a ring around
    it: at `reset_weight` one such frame (a misread) does not move the estimate off the
    cloud, frame after frame of it (a kidnap) does; at 1 the first frame alone decides."""
    one = perceive((1000.0, 800.0, 1.2), exact_oracle, np.random.default_rng(7))

    def moved(params, frames):
        f = confident_elsewhere(params)
        out = []
        for _ in range(frames):
            f.w_slow, f.w_fast = 0.9, 0.01  # lost
            f.correct(one, FIELD)
            e = f.estimate()
            out.append(math.hypot(e.x + 500.0, e.y - 800.0))  # from the old cloud
        return out

    held = moved(MclParams(), 10)
    assert held[0] < 100.0 and max(held) > 1000.0
    assert moved(MclParams(reset_weight=1.0), 1)[0] > 1000.0


def test_a_lost_filter_that_sees_only_a_goal_re_seeds_around_its_centre(exact_oracle):
    """Posts whose side perception may swap are no anchors, but a lost filter with nothing
    better samples from the goal they belong to (its centre): a ring around it; not lost,
    it keeps its cloud."""
    seen = perceive((0.0, 0.0, 0.0), exact_oracle, np.random.default_rng(7))
    assert len(seen.anchors) == 0 and len(seen.fallback) == 1
    goal = max(FIELD.goals.values())  # the goal at +x, ahead
    np.testing.assert_allclose(seen.fallback[0, :2], goal)
    f = confident_elsewhere(MclParams())
    f.w_slow, f.w_fast = 0.9, 0.3  # not lost
    assert f.correct(seen, FIELD).replaced == 0
    f.w_slow, f.w_fast = 0.9, 0.01  # lost
    assert f.correct(seen, FIELD).replaced > 0
    ring = np.hypot(f.particles.x - goal[0], f.particles.y - goal[1])
    assert np.sum(np.abs(ring - math.hypot(*goal)) < 400.0) >= MclParams().particles // 5



def goal_ahead(pose, distance_known: bool, params: MclParams | None = None):
    """Both posts of the goal at +x seen exactly from pose, each with its side, and the goal
    complete, as observations; `distance_known` False: the posts' feet were not seen (their
    distances and the goal's are 0)."""
    keys = [k for k in FIELD.posts if FIELD.posts[k][0] > 0]
    seen = [sighting(pose, FIELD.posts[k]) for k in keys]
    posts = [GoalPostPercept(k[0], k[1], float(s[2]) if distance_known else 0.0, float(s[3]))
             for k, s in zip(keys, seen, strict=True)]
    centre = sighting(pose, FIELD.goals[keys[0][0]])
    goal = GoalPercept(keys[0][0], float(centre[2]) if distance_known else 0.0,
                       float(centre[3]), float(seen[0][3]), float(seen[1][3]), True)
    return observations(LandmarkPercept([], posts, [goal]), LinePercept(), FIELD,
                        params or MclParams())


def test_posts_and_goals_of_unknown_distance_are_nothing_to_sample_from():
    """A post whose foot was not seen has a bearing and no distance: a donut of radius 0 (or
    a triangulation from it) would put the robot on the post. Such posts and goals are no
    anchors even when sides are trusted, and no fallback of a lost filter."""
    pose = (800.0, -300.0, 0.2)
    trusted = dataclasses.replace(MclParams(), post_side_swap=0.0)
    assert len(goal_ahead(pose, True, trusted).anchors) == 2
    assert len(goal_ahead(pose, True).fallback) == 1  # the complete goal's centre
    for params in (trusted, MclParams()):
        blind = goal_ahead(pose, False, params)
        assert blind.count == 2  # their bearings still weigh the particles
        assert len(blind.anchors) == 0 and len(blind.fallback) == 0


def test_a_lost_filter_seeing_posts_of_unknown_distance_keeps_its_cloud():
    f = confident_elsewhere(MclParams())
    f.w_slow, f.w_fast = 0.9, 0.01  # lost
    assert f.correct(goal_ahead((800.0, -300.0, 0.2), False), FIELD).replaced == 0
    assert np.hypot(f.particles.x + 500.0, f.particles.y - 800.0).max() < 1e-9


def test_donut_samples_near_points_lie_where_the_ring_is_nearest_them():
    anchor = np.array([1350.0, 1950.0, 1500.0, 0.3, 0.0, 0.0])
    near = np.array([[1350.0, 0.0], [0.0, 1950.0]])  # below and left of the beacon
    samples = donut(anchor, 100, np.random.default_rng(5), near=near,
                    bounds=(FIELD.carpet_x, FIELD.carpet_y))
    np.testing.assert_allclose(samples[:2, :2], [[1350.0, 450.0], [-150.0, 1950.0]], atol=1e-6)
    bearing = np.arctan2(1950.0 - samples[:, 1], 1350.0 - samples[:, 0]) - samples[:, 2]
    np.testing.assert_allclose(wrap(bearing - 0.3), 0.0, atol=1e-9)
    phi = np.arctan2(samples[2:, 1] - 1950.0, samples[2:, 0] - 1350.0)
    assert np.ptp(phi) > 4.0  # the rest all around


ROBOT = (1000.0, 800.0, 1.2)  # sees one beacon, 1.2 m away, nearly ahead


def one_beacon(exact_oracle):
    """The beacon alone that a robot at ROBOT sees (no lines: every pose on its ring fits)."""
    seen = perceive(ROBOT, exact_oracle, np.random.default_rng(7))
    assert len(seen.anchors) == 1
    return dataclasses.replace(seen, lines=NO_LINES)


def lost_cloud_after(one, cloud, params):
    """A lost filter whose whole cloud is at the pose `cloud`, after one frame seeing `one`:
    how many particles it re-seeded, and its particles."""
    from spqr.localization.filter import MonteCarloFilter

    f = MonteCarloFilter(params, np.random.default_rng(3))
    f.reset(np.tile(cloud, (params.particles, 1)))
    f.w_slow, f.w_fast = 0.9, 0.01  # lost
    return f.correct(one, FIELD).replaced, f.particles


def test_near_misses_are_poses_at_the_landmarks_distance_seeing_it_near_its_bearing(
        exact_oracle):
    """A heading behind a turn, or a place a little along the ring, misfits the landmark by
    a little; a pose at another distance, or seeing it far off its bearing, is no near miss
    (it may be a kidnapped robot's)."""
    anchor = one_beacon(exact_oracle).anchors[0]
    lx, ly, radius = anchor[:3]
    x, y, th = ROBOT
    phi = math.atan2(y - ly, x - lx) + 0.2  # 240 mm along the ring, seeing the beacon ahead
    along_ring = (lx + radius * math.cos(phi), ly + radius * math.sin(phi), phi + math.pi)
    poses = np.array([ROBOT, (x, y, th - 0.3), along_ring,
                      (x - 400.0, y - 700.0, th),  # 0.8 m farther from the beacon
                      (x, y, th + 0.5)])  # facing 0.5 rad away
    near = near_misses(anchor, poses[:, 0], poses[:, 1], poses[:, 2], 3.0, 0.35)
    assert near.tolist() == [True, True, True, False, False]


def test_a_lost_filter_whose_heading_lags_re_seeds_half_of_a_donut_beside_its_cloud(
        exact_oracle):
    """A lost cloud in the right place, its heading 0.2 rad behind a turn (6 bearing
    sigmas off the beacon): at `donut_near` 0.5 half of the ring's poses are drawn where the
    ring passes the cloud, turned to see the beacon at its bearing, so the heading is
    corrected beside where the cloud was, not thrown to wherever the ring meets the next
    bearing; the other half covers the whole ring."""
    one = one_beacon(exact_oracle)
    cloud = (ROBOT[0], ROBOT[1], ROBOT[2] - 0.2)

    def beside(params):
        replaced, p = lost_cloud_after(one, cloud, params)
        fresh = np.abs(wrap(p.theta - cloud[2])) > 1e-9  # the cloud's own poses kept theirs
        there = fresh & (np.hypot(p.x - cloud[0], p.y - cloud[1]) < 250.0)
        return replaced, int(there.sum()), p.theta[there]

    replaced, near, heading = beside(MclParams(donut_near=0.5))
    assert replaced == MclParams().particles // 2
    assert near >= 0.4 * replaced  # (after resampling: the new poses fit, the cloud not)
    assert abs(np.median(wrap(heading - ROBOT[2]))) < 0.05  # the lag corrected
    assert beside(MclParams())[1] < 0.3 * replaced  # the default 0: the whole ring only


def test_a_kidnapped_cloud_gets_no_donut_beside_it(exact_oracle):
    """A lost cloud 0.8 m off the beacon's ring, or at its distance but facing 0.5 rad away,
    is no near miss: the filter re-seeds the whole ring, particle for particle what it does
    at `donut_near` 0, the default (no sample is drawn beside it, nor a random number spent)."""
    one = one_beacon(exact_oracle)
    for cloud in ((ROBOT[0] - 400.0, ROBOT[1] - 700.0, ROBOT[2]),
                  (ROBOT[0], ROBOT[1], ROBOT[2] + 0.5)):
        replaced, p = lost_cloud_after(one, cloud, MclParams(donut_near=0.5))
        alone, q = lost_cloud_after(one, cloud, MclParams())
        assert replaced == alone == MclParams().particles // 2
        np.testing.assert_array_equal(np.column_stack((p.x, p.y, p.theta, p.weight)),
                                      np.column_stack((q.x, q.y, q.theta, q.weight)))
