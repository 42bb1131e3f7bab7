"""A goal post is the goal blob's side only where that side is the post's own.

A robot before the goal, or the image border, cuts the goal blob, and the blob's edge there
is no post: in camera matches (development seeds 60-61) such edges were most of the posts
beyond 3 m off by more than 0.03 rad, and they read 6 % far. Rendered views from 3 m before
the skyblue goal: a robot on the line of sight to its left post, the goal at either border;
an uncut goal still gives both posts, to the post's width and a few per cent.
"""

import math

import pytest
from object_views import Scene, angle_error, polar_of, see

from spqr.field import FIELD
from spqr.field.model import Color
from spqr.perception.beacons import detect_beacons
from spqr.perception.goals import detect_goal
from spqr.representations.percepts import PostSide

GOAL = FIELD.goals[Color.SKYBLUE]
OBSERVER = (GOAL.line_x - 3000.0, 0.0, 0.0)  # facing the goal
BEARING = 0.01  # rad: a post's width at 5 m
DISTANCE = 0.06  # of the distance: a pixel of the post's height at 3-4 m


def sighting(scene: Scene):
    classes, blobs, projection = see(scene)
    bands = {k for b in detect_beacons(blobs, projection) for k in b.regions}
    return detect_goal(classes, blobs, projection, Color.SKYBLUE, bands)


def assert_true_posts(scene: Scene, posts) -> None:
    """Every post lies where the post of its side (of unknown side: the nearer) truly is."""
    truth = [polar_of(scene, *xy) for xy in GOAL.posts]
    for post in posts:
        if post.side is PostSide.UNKNOWN:
            d, b = min(truth, key=lambda t: angle_error(post.bearing, t[1]))
        else:
            d, b = truth[0 if post.side is PostSide.LEFT else 1]
        assert angle_error(post.bearing, b) <= BEARING, (post, b)
        assert post.distance == 0.0 or abs(post.distance / d - 1.0) <= DISTANCE, (post, d)


@pytest.mark.parametrize("share", [0.25, 0.4], ids=["near", "halfway"])
@pytest.mark.parametrize("aside", [0.0, 60.0], ids=["on the line", "60 mm out"])
def test_a_robot_before_a_post_cuts_the_goal_there(share, aside):
    # a blue robot on the line of sight to the left post, share of the way there
    left = GOAL.posts[0]
    robot = (OBSERVER[0] + share * (left[0] - OBSERVER[0]), share * left[1] + aside, 0.0)
    scene = Scene(OBSERVER, others=(robot,))
    seen = sighting(scene)
    assert not seen.goal.complete
    assert_true_posts(scene, seen.posts)
    assert [p.side for p in seen.posts] == [PostSide.RIGHT]


@pytest.mark.parametrize("pan", [-0.45, 0.45], ids=["left border", "right border"])
def test_a_goal_cut_by_the_image_border_gives_only_its_post_in_view(pan):
    scene = Scene(OBSERVER, (0.0, pan, 0.0))
    seen = sighting(scene)
    assert not seen.goal.complete
    assert_true_posts(scene, seen.posts)
    assert [p.side for p in seen.posts] == [PostSide.RIGHT if pan < 0 else PostSide.LEFT]


@pytest.mark.parametrize("distance", [3000.0, 4000.0])
def test_an_uncut_goal_gives_both_posts(distance):
    scene = Scene((GOAL.line_x - distance, 150.0, math.radians(5.0)))
    seen = sighting(scene)
    assert seen.goal.complete
    assert sorted(p.side.name for p in seen.posts) == ["LEFT", "RIGHT"]
    assert all(p.distance > 0.0 for p in seen.posts)
    assert_true_posts(scene, seen.posts)
