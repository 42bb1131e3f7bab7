"""Oracle: beacons, goal posts, goals and field lines from known poses (noise-free mode)."""

import math

import numpy as np
import pytest

from spqr.field import FIELD, Color, Pose2D
from spqr.representations.percepts import PostSide
from spqr.sim.oracle import Oracle
from spqr.sim.oracle_config import OracleConfig

EXACT = Oracle(OracleConfig.exact())
LEVEL = (0.0, 0.0, 0.0)


def percepts(pose, head=LEVEL, others=(), oracle=EXACT, seed=0):
    robots = np.array([(pose.x, pose.y, pose.theta), *others], dtype=float).reshape(-1, 3)
    teams = np.zeros(len(robots), dtype=int)
    return oracle.perceive(pose, head, (0.0, -5000.0), robots, teams,
                           np.random.default_rng(seed), observer=0)


def beacon_names(pose, head=LEVEL, others=()):
    return [b.name for b in percepts(pose, head, others).landmarks.beacons]


def test_facing_a_beacon_across_the_field_sees_only_that_beacon_with_its_colours():
    (beacon,) = percepts(Pose2D(1350.0, 0.0, math.pi / 2)).landmarks.beacons
    assert (beacon.name, beacon.top, beacon.bottom) == ("skyblue-pink", Color.SKYBLUE, Color.PINK)
    assert beacon.distance == pytest.approx(1950.0)
    assert beacon.bearing == pytest.approx(0.0, abs=1e-12)


def test_facing_the_other_side_sees_the_pink_on_top_beacon():
    assert beacon_names(Pose2D(-1350.0, 0.0, -math.pi / 2)) == ["pink-yellow"]


def test_panning_the_head_turns_the_view_to_the_other_beacon():
    pose = Pose2D(0.0, 0.0, math.pi / 2)
    bearing = math.atan2(1350.0, 1950.0)
    assert beacon_names(pose) == []
    assert beacon_names(pose, head=(0.0, bearing, 0.0)) == ["yellow-pink"]
    assert beacon_names(pose, head=(0.0, -bearing, 0.0)) == ["skyblue-pink"]


def test_a_beacon_behind_a_nearby_robot_is_hidden():
    pose = Pose2D(1350.0, 0.0, math.pi / 2)
    assert beacon_names(pose, others=[(1350.0, 400.0, 0.0)]) == []


def test_facing_the_skyblue_goal_sees_both_posts_at_their_bearings():
    posts = {p.side: p for p in percepts(Pose2D()).landmarks.posts}
    assert set(posts) == {PostSide.LEFT, PostSide.RIGHT}
    assert all(p.goal is Color.SKYBLUE for p in posts.values())
    bearing = math.atan2(400.0, 2700.0)
    assert posts[PostSide.LEFT].bearing == pytest.approx(bearing)
    assert posts[PostSide.RIGHT].bearing == pytest.approx(-bearing)
    assert posts[PostSide.LEFT].distance == pytest.approx(math.hypot(2700.0, 400.0))


def test_the_whole_goal_is_seen_complete_with_its_centre_and_extent():
    (goal,) = percepts(Pose2D()).landmarks.goals
    assert goal.color is Color.SKYBLUE and goal.complete
    assert goal.bearing == pytest.approx(0.0, abs=1e-12)
    assert goal.distance == pytest.approx(2700.0)
    assert goal.left_bearing == pytest.approx(math.atan2(400.0, 2700.0))
    assert goal.right_bearing == pytest.approx(-goal.left_bearing)


def test_facing_the_yellow_goal_its_left_post_is_on_the_left():
    seen = percepts(Pose2D(0.0, 0.0, math.pi)).landmarks
    posts = {p.side: p for p in seen.posts}
    assert [g.color for g in seen.goals] == [Color.YELLOW]
    assert posts[PostSide.LEFT].bearing > 0.0 > posts[PostSide.RIGHT].bearing


def test_a_lone_post_at_the_image_border_cannot_tell_which_post_it_is():
    seen = percepts(Pose2D(2200.0, -900.0, 0.44)).landmarks
    (post,) = seen.posts
    assert post.side is PostSide.UNKNOWN
    expected = Pose2D(2200.0, -900.0, 0.44).to_local(*FIELD.goals[Color.SKYBLUE].posts[1])
    assert post.bearing == pytest.approx(math.atan2(expected[1], expected[0]))
    assert not seen.goals[0].complete


def test_turning_towards_the_goal_identifies_the_post_from_the_goal_colour_beside_it():
    (post,) = percepts(Pose2D(2200.0, -900.0, 0.52)).landmarks.posts
    assert post.side is PostSide.RIGHT


def test_line_ahead_is_seen_as_a_segment_on_the_penalty_box_front():
    (line,) = percepts(Pose2D(1000.0, 0.0, 0.0), head=(-0.3, 0.0, 0.0)).lines.segments
    assert line.x1 == pytest.approx(1050.0) and line.x2 == pytest.approx(1050.0)
    assert abs(line.y2 - line.y1) > 500.0
    assert line.rho == pytest.approx(1050.0) and line.theta == pytest.approx(0.0, abs=1e-9)


def test_lines_beyond_the_line_range_are_not_seen():
    near = percepts(Pose2D(-2200.0, 0.0, 0.0)).lines.segments
    limit = EXACT.config.line.max_range
    assert near
    for s in near:
        assert math.hypot(s.x1, s.y1) <= limit + 1e-6
        assert math.hypot(s.x2, s.y2) <= limit + 1e-6
    assert percepts(Pose2D(0.0, 0.0, 0.0), head=(-0.3, 0.0, 0.0)).lines.segments == []


def test_noisy_landmarks_scatter_around_the_truth():
    noisy = Oracle()
    frames = [percepts(Pose2D(), oracle=noisy, seed=s).landmarks.goals for s in range(200)]
    goals = [g[0] for g in frames if g]
    assert 100 < len(goals) < 200  # some misses at 2.7 m
    sigma = noisy.config.goal.bearing_sigma  # the core; a tail of outliers beyond it
    bearings = np.array([g.bearing for g in goals])
    assert np.median([g.distance for g in goals]) == pytest.approx(2700.0, rel=0.03)
    assert 1.4826 * np.median(np.abs(bearings - np.median(bearings))) == pytest.approx(
        sigma, rel=0.35)


def test_a_robot_standing_on_a_line_hides_the_part_behind_it():
    pose, head = Pose2D(1000.0, 0.0, 0.0), (-0.3, 0.0, 0.0)
    (whole,) = percepts(pose, head).lines.segments
    (piece,) = percepts(pose, head, others=[(1950.0, 60.0, math.pi / 2)]).lines.segments
    assert piece.x1 == pytest.approx(1050.0) and piece.x2 == pytest.approx(1050.0)
    assert abs(piece.y2 - piece.y1) < abs(whole.y2 - whole.y1) / 2 + 1.0
    # the longer visible piece is the right one (-y), beyond the robot's shadow
    assert max(piece.y1, piece.y2) < 0.0


def test_a_robot_beside_the_view_does_not_shorten_lines():
    pose, head = Pose2D(1000.0, 0.0, 0.0), (-0.3, 0.0, 0.0)
    assert (percepts(pose, head).lines.segments
            == percepts(pose, head, others=[(1500.0, 900.0, 0.0)]).lines.segments)
