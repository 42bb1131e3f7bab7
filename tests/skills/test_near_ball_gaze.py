"""The head on a near ball: the lens stays clear of it and the camera sees it as close as the
head's geometry allows (rendered frames through the calibrated table and the ball detector)."""

import math
from functools import cache

import numpy as np
import pytest

from spqr.field import FIELD, camera_transform
from spqr.perception.ball import detect_ball
from spqr.perception.blobs import find_blobs
from spqr.perception.color_table import ColorTable
from spqr.perception.modules import DEFAULT_TABLE
from spqr.perception.projection import Projection
from spqr.representations.percepts import BallPercept
from spqr.sim.camera import CameraRenderer
from spqr.skills.head import LENS_CLEARANCE, SCAN_VIEWS, look_at, scan

BALL = 2  # the ball's colour class


@cache
def _renderer() -> CameraRenderer:
    return CameraRenderer()


def _ball_at(distance: float, bearing_deg: float) -> tuple[float, float]:
    b = math.radians(bearing_deg)
    return distance * math.cos(b), distance * math.sin(b)


def _lens_gap(head: tuple[float, float, float], lx: float, ly: float) -> float:
    """mm between the lens and the ball's surface."""
    lens = camera_transform(*head)[:3, 3]
    return float(np.linalg.norm(np.array((lx, ly, FIELD.ball_radius)) - lens)) - FIELD.ball_radius


def _seen(lx: float, ly: float) -> tuple[int, BallPercept]:
    """Ball pixels (the renderer's labels) and the ball percept of a standing robot at the
    origin looking at a ball at (lx, ly) with `look_at`'s head."""
    head = look_at(lx, ly)
    image, truth = _renderer().render(np.zeros((1, 3)), np.zeros(1, int), np.array([head]),
                                      (lx, ly), 0, 0.0)
    classes = ColorTable.load(DEFAULT_TABLE).classify(image.yuv)
    percept = detect_ball(classes, find_blobs(classes), Projection.from_joints(*head)).percept
    return int(np.count_nonzero(truth.labels == BALL)), percept


# the nearest distance (mm) the camera sees a ball at each bearing with the lens clear of it
NEAREST = {0.0: 150.0, 20.0: 150.0, -20.0: 150.0, 40.0: 130.0, -40.0: 130.0}


@pytest.mark.parametrize("bearing", sorted(NEAREST))
def test_a_near_ball_is_seen_and_ranged_down_to_the_nearest_distance_the_head_allows(bearing):
    for distance in (NEAREST[bearing], 170.0, 190.0, 220.0, 260.0, 300.0):
        lx, ly = _ball_at(distance, bearing)
        pixels, ball = _seen(lx, ly)
        assert pixels > 1000 and ball.seen, (distance, bearing, pixels)
        assert math.hypot(ball.x - lx, ball.y - ly) < 25.0, (distance, bearing, ball)


def test_the_lens_stays_clear_of_a_ball_anywhere_near_the_robot():
    for distance in np.arange(110.0, 460.0, 20.0):
        for bearing in np.arange(-90.0, 91.0, 15.0):
            lx, ly = _ball_at(distance, bearing)
            assert _lens_gap(look_at(lx, ly), lx, ly) >= LENS_CLEARANCE - 1e-6, (distance, bearing)


def test_a_ball_nearer_than_any_clear_view_gets_no_lens_inside_it_and_no_pixel():
    pixels, ball = _seen(125.0, 0.0)  # under the chin: between the front legs
    assert pixels == 0 and not ball.seen
    assert _lens_gap(look_at(125.0, 0.0), 125.0, 0.0) >= LENS_CLEARANCE


@pytest.mark.parametrize("distance, bearing", [(600.0, 30.0), (1200.0, -10.0), (2500.0, 0.0)])
def test_a_far_ball_is_near_the_image_centre(distance, bearing):
    lx, ly = _ball_at(distance, bearing)
    rel = np.array((lx, ly, FIELD.ball_radius))
    chain = camera_transform(*look_at(lx, ly))
    q = chain[:3, :3].T @ (rel - chain[:3, 3])
    # within a tenth of the image's half-width and a fifth of its half-height of the centre
    assert abs(q[1] / q[0]) < 0.1 * math.tan(math.radians(28.45))
    assert abs(q[2] / q[0]) < 0.2 * math.tan(math.radians(22.6))


def _scan_seeing(lx: float, ly: float) -> tuple[int, BallPercept]:
    """What the search scan's feet view sees of a ball at (lx, ly) when its pan sweeps past
    the ball's bearing."""
    bearing = math.atan2(ly, lx - 67.5)
    feet = len(SCAN_VIEWS) - 1  # the last view: at the feet, one sweep of pi s
    time = feet * math.pi + (math.pi - math.asin(bearing / 1.4)) / 2.0  # pan = 1.4 sin(2 t)
    head = scan(time)
    assert head[0] == SCAN_VIEWS[feet][0] and abs(head[1] - bearing) < 1e-9
    image, truth = _renderer().render(np.zeros((1, 3)), np.zeros(1, int), np.array([head]),
                                      (lx, ly), 0, 0.0)
    classes = ColorTable.load(DEFAULT_TABLE).classify(image.yuv)
    percept = detect_ball(classes, find_blobs(classes), Projection.from_joints(*head)).percept
    return int(np.count_nonzero(truth.labels == BALL)), percept


@pytest.mark.parametrize("distance, bearing", [(170.0, 0.0), (220.0, 0.0), (170.0, 40.0),
                                               (280.0, -30.0)])
def test_the_search_scan_looks_at_the_feet_with_the_lens_clear_of_a_ball_there(distance, bearing):
    lx, ly = _ball_at(distance, bearing)
    pixels, ball = _scan_seeing(lx, ly)
    assert pixels > 1000 and ball.seen and math.hypot(ball.x - lx, ball.y - ly) < 30.0
