"""Ball recall and false balls per minute of the match summary, against the true camera."""

import math

import numpy as np

from spqr.experiments.percept_quality import INTRINSICS, LENS, STANCE, BallQuality, balls_in_view
from spqr.field import FIELD, Pose2D
from spqr.field.camera import camera_pose, global_to_pixel
from spqr.representations.percepts import BallPercept

LEVEL = (0.0, 0.0, 0.0)  # head tilt, pan, nod: looking straight ahead
AHEAD = (1000.0, 0.0)    # the true ball, 1 m in front of a robot at the origin facing +x


def test_a_ball_in_front_seen_where_it_is_is_recalled():
    q = BallQuality(1)
    q.observe(0, (0.0, 0.0, 0.0), LEVEL, AHEAD, BallPercept(True, 1050.0, math.radians(2.0)))
    q.observe(0, (0.0, 0.0, 0.0), LEVEL, AHEAD, BallPercept())  # missed once
    assert q.recall(0) == 0.5 and q.false_per_minute(0) == 0.0


def test_a_ball_percept_off_the_ball_or_behind_the_camera_is_false():
    q = BallQuality(1)
    q.observe(0, (0.0, 0.0, 0.0), LEVEL, AHEAD, BallPercept(True, 1000.0, math.radians(20.0)))
    q.observe(0, (0.0, 0.0, math.pi), LEVEL, AHEAD, BallPercept(True, 1000.0, 0.0))  # facing away
    assert q.in_view.tolist() == [1] and q.false.tolist() == [2] and q.recall(0) == 0.0
    # a false percept in every sampled frame: 30 a second, whatever SAMPLE_EVERY is
    assert math.isclose(q.false_per_minute(0), 30 * 60.0)


def test_turning_the_head_away_takes_the_ball_out_of_view():
    q = BallQuality(1)
    q.observe(0, (0.0, 0.0, 0.0), (0.0, math.radians(80.0), 0.0), AHEAD, BallPercept())
    assert q.in_view.tolist() == [0] and q.recall(0) is None


def test_the_compiled_view_test_agrees_with_the_camera_pose_projection():
    """`balls_in_view` (all robots of a frame in one call) against the ball projected with
    the 4 x 4 camera pose of `spqr.field.camera`, on 2000 random bodies, heads and balls
    around them."""
    rng = np.random.default_rng(8)
    n = 2000
    bodies = np.column_stack([rng.uniform(-2500, 2500, n), rng.uniform(-1800, 1800, n),
                              rng.uniform(-math.pi, math.pi, n)])
    heads = np.column_stack([rng.uniform(-1.5, 0.2, n), rng.uniform(-1.6, 1.6, n),
                             rng.uniform(-0.3, 0.8, n)])
    reach, turn = rng.uniform(50.0, 3000.0, n), bodies[:, 2] + rng.uniform(-1.2, 1.2, n)
    balls = bodies[:, :2] + reach[:, None] * np.column_stack([np.cos(turn), np.sin(turn)])
    radius, i = FIELD.ball_radius, INTRINSICS
    expected = []
    for body, head, ball in zip(bodies, heads, balls, strict=True):
        camera = camera_pose(Pose2D(*body), tuple(head))
        centre = np.array([ball[0], ball[1], radius])
        depth = float((centre - camera[:3, 3]) @ camera[:3, 0])
        u, v, _ = global_to_pixel(centre, camera, i)
        du = max(0.0, -float(u), float(u) - i.width)
        dv = max(0.0, -float(v), float(v) - i.height)
        disc = i.fu * radius / depth
        expected.append(depth > radius and du * du + dv * dv < disc * disc)
    seen = [balls_in_view(bodies[k:k + 1], heads[k:k + 1], *balls[k], radius, STANCE, LENS,
                          float(i.width), float(i.height))[0] for k in range(n)]
    assert 200 < sum(expected) < n - 200  # both answers are well represented
    assert seen == expected
