"""Ball recall and false balls per minute of the match summary, against the true camera."""

import math

import numpy as np

from spqr.experiments.percept_quality import (
    LENS,
    NEAR,
    STANCE,
    BallQuality,
    balls_in_view,
    pyramid_distance,
)
from spqr.field import FIELD, Pose2D
from spqr.field.camera import camera_pose
from spqr.representations.percepts import BallPercept
from spqr.sim.camera import CameraRenderer
from spqr.sim.render_scene import OBJ_BALL
from spqr.sim.visibility import LN_TAN_H, LN_TAN_V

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


def _sphere_points(count: int) -> np.ndarray:
    """`count` points spread evenly over the unit sphere (a Fibonacci lattice)."""
    k = np.arange(count) + 0.5
    z = 1.0 - 2.0 * k / count
    ring, turn = np.sqrt(1.0 - z * z), math.pi * (3.0 - math.sqrt(5.0)) * k
    return np.column_stack([ring * np.cos(turn), ring * np.sin(turn), z])


def test_the_compiled_view_test_agrees_with_points_of_the_sphere_in_the_image():
    """`balls_in_view` (all robots of a frame in one call) against 2000 points of the ball's
    surface taken through the 4 x 4 camera pose of `spqr.field.camera`: the ball is in view
    when one of them projects into the frame in front of the lens; on 2000 random bodies,
    heads and balls around them, balls at the chin among them. Where the two differ the ball
    only grazes the view pyramid (the points are ~3 mm apart). A lens inside the ball (the
    simulator's head can dip into it) sees nothing: the renderer draws no ball there."""
    rng = np.random.default_rng(8)
    n = 2000
    bodies = np.column_stack([rng.uniform(-2500, 2500, n), rng.uniform(-1800, 1800, n),
                              rng.uniform(-math.pi, math.pi, n)])
    heads = np.column_stack([rng.uniform(-1.5, 0.2, n), rng.uniform(-1.6, 1.6, n),
                             rng.uniform(-0.3, 0.8, n)])
    reach, turn = rng.uniform(100.0, 3000.0, n), bodies[:, 2] + rng.uniform(-1.2, 1.2, n)
    reach[:400] = rng.uniform(100.0, 250.0, 400)  # at the chin
    balls = bodies[:, :2] + reach[:, None] * np.column_stack([np.cos(turn), np.sin(turn)])
    radius, tan_h, tan_v = FIELD.ball_radius, LENS[LN_TAN_H], LENS[LN_TAN_V]
    surface = radius * _sphere_points(2000)
    seen = np.array([balls_in_view(bodies[k:k + 1], heads[k:k + 1], *balls[k], radius,
                                   STANCE[None, :], LENS)[0] for k in range(n)])
    expected, margins, near_lens = [], [], 0
    for body, head, ball in zip(bodies, heads, balls, strict=True):
        camera = camera_pose(Pose2D(*body), tuple(head))
        local = (np.array([ball[0], ball[1], radius]) + surface - camera[:3, 3]) @ camera[:3, :3]
        d, s, t = local[:, 0], local[:, 1], local[:, 2]
        centre = local.mean(axis=0)
        outside = float(centre @ centre) > radius * radius  # a lens inside the ball sees none
        expected.append(outside and bool(np.any((np.abs(s) <= tan_h * d)
                                                & (np.abs(t) <= tan_v * d))))
        near_lens += bool(centre[0] <= radius) and expected[-1]
        margins.append(pyramid_distance(*centre, tan_h, tan_v) - radius)
    assert 200 < sum(expected) < n - 200  # both answers are well represented
    assert near_lens >= 3  # balls nearer the lens than their radius, in view
    differ = [m for m, a, b in zip(margins, seen.tolist(), expected, strict=True) if a != b]
    assert len(differ) <= 5 and all(abs(m) < 0.5 for m in differ), differ


def test_a_ball_at_the_chin_nearer_the_lens_than_its_radius_fills_the_image_and_is_in_view():
    """The head down at a ball 220 mm ahead: the renderer fills all of the image with it
    and its centre lies nearer the lens than the ball's radius (the image disc f R / depth
    this test used to take called it out of view)."""
    head, ball = (-1.0, 0.0, 0.0), (220.0, 0.0)
    camera = camera_pose(Pose2D(0.0, 0.0, 0.0), head)
    depth = float((np.array([ball[0], ball[1], FIELD.ball_radius]) - camera[:3, 3]) @ camera[:3, 0])
    assert depth < FIELD.ball_radius
    _, truth = CameraRenderer(workers=1).render(np.zeros((1, 3)), np.zeros(1, int),
                                                np.array([head]), ball, 0, 0.0)
    assert (truth.objects == OBJ_BALL).mean() > 0.5
    q = BallQuality(1)
    q.observe(0, (0.0, 0.0, 0.0), head, ball, BallPercept(True, 225.0, math.radians(2.0)))
    assert (q.in_view.tolist(), q.right.tolist(), q.false.tolist()) == ([1], [1], [0])


def test_a_near_ball_placed_within_a_ball_diameter_is_right_whatever_its_bearing():
    """At 230 mm the 5 deg gate is 20 mm wide: a percept 30 mm off (7.5 deg) names the ball;
    one 200 mm off does not."""
    head, ball = (-1.0, 0.0, 0.0), (230.0, 0.0)
    q = BallQuality(1)
    q.observe(0, (0.0, 0.0, 0.0), head, ball, BallPercept(True, 228.0, math.radians(7.5)))
    q.observe(0, (0.0, 0.0, 0.0), head, ball, BallPercept(True, 230.0, math.radians(52.0)))
    assert (q.in_view.tolist(), q.right.tolist(), q.false.tolist()) == ([2], [1], [1])
    assert NEAR == 2 * FIELD.ball_radius


def test_the_body_sway_moves_the_view():
    """A ball just below the bottom edge of the standing camera comes into view when the
    body pitches nose-down by 0.08 rad (the renderer sways the camera the same way)."""
    head, body = (0.0, 0.0, 0.0), np.zeros((1, 3))
    ball, below = None, None
    for x in np.arange(300.0, 1200.0, 5.0):  # the nearest ball the standing camera sees
        if balls_in_view(body, np.array([head]), x, 0.0, FIELD.ball_radius,
                         STANCE[None, :], LENS)[0]:
            ball, below = (x, 0.0), (x - 20.0, 0.0)
            break
    assert ball is not None
    still, swayed = BallQuality(1), BallQuality(1)
    still.observe_team([0], body, np.array([head]), below, [BallPercept()])
    swayed.observe_team([0], body, np.array([head]), below, [BallPercept()],
                        sway=np.array([[0.08, 0.0, 0.0]]))
    assert still.in_view.tolist() == [0] and swayed.in_view.tolist() == [1]
