"""The match summary's ball quality on rendered frames: a ball cut by the image border, its
centre outside the frame, that perception finds by its visible arc is a right percept, not
a false ball (it was counted false when only centres in the frame were in view)."""

import math

from object_views import Scene, see

from spqr.experiments.percept_quality import BallQuality
from spqr.perception.ball import detect_ball
from spqr.perception.projection import Projection

HEAD = (-0.2, 0.0, 0.0)  # tilt, pan, nod
ORIGIN = (0.0, 0.0, 0.0)


def _quality(at: tuple[float, float]) -> BallQuality:
    """BallQuality after one frame of a robot at the origin seeing the ball whose centre
    projects to image point `at` (u, v px)."""
    ground, _ = Projection.from_joints(*HEAD).ground(*at, 42.0)
    ball = (float(ground[0]), float(ground[1]))
    classes, blobs, projection = see(Scene(ORIGIN, HEAD, ball=ball))
    percept = detect_ball(classes, blobs, projection).percept
    assert percept.seen
    q = BallQuality(1)
    q.observe(0, ORIGIN, HEAD, ball, percept)
    return q


def test_a_ball_cut_by_the_border_found_by_its_arc_is_right():
    for at in [(212.0, 100.0), (-4.0, 70.0), (104.0, 163.0)]:  # right, left, bottom
        q = _quality(at)
        assert (q.in_view.tolist(), q.right.tolist(), q.false.tolist()) == ([1], [1], [0]), at


def test_a_ball_inside_the_frame_stays_right_and_one_far_outside_is_out_of_view():
    q = _quality((104.0, 80.0))
    assert q.recall(0) == 1.0 and q.false_per_minute(0) == 0.0
    far = BallQuality(1)
    far.observe(0, ORIGIN, (0.0, math.radians(80.0), 0.0), (1000.0, 0.0), detect_ball(
        *see(Scene(ORIGIN, (0.0, math.radians(80.0), 0.0), ball=(1000.0, 0.0)))).percept)
    assert far.in_view.tolist() == [0] and far.false.tolist() == [0]
