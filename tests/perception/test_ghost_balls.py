"""Ghost balls: goal colours that the constant-light table reads as orange under warm, dim
light (the lighting challenge's `combined` schedule at 102 s: 3000 K, 450 lux, one side
dark) are no ball, while a real ball in that light in front of the goal still is."""

import math
from functools import cache

import numpy as np
import pytest
from object_views import Scene, _table, angle_error, polar_of, render

from spqr.field import FIELD
from spqr.field.model import Color
from spqr.perception.ball import detect_ball
from spqr.perception.blobs import find_blobs
from spqr.perception.projection import Projection
from spqr.representations.camera import COLOR_CODE
from spqr.sim.camera import CameraRenderer
from spqr.sim.lighting_schedule import load_schedule

WARM_DIM = 102.0  # s into the schedule
NOISE_SEED = 7  # the sensor noise (a development seed, as conftest.TEST_SEED)
GOAL = FIELD.goals[Color.YELLOW]
ORANGE = COLOR_CODE[Color.ORANGE]


@cache
def _renderer() -> CameraRenderer:
    return CameraRenderer(load_schedule("combined", seed=NOISE_SEED))


def _facing_goal(distance: float, y: float, ball: tuple[float, float] = (5000.0, 5000.0)
                 ) -> Scene:
    return Scene((GOAL.line_x - GOAL.sign * distance, y, 0.0 if GOAL.sign > 0 else math.pi),
                 ball=ball)


def _table_view(scene: Scene):
    classes = _table().classify(render(scene, _renderer(), WARM_DIM)[0].yuv)
    return classes, find_blobs(classes), Projection.from_joints(*scene.head)


@pytest.mark.parametrize("distance, y", [(1500.0, -400.0), (2000.0, 200.0), (3000.0, 600.0)])
def test_goal_read_as_orange_under_warm_dim_light_is_no_ball(distance, y):
    classes, blobs, projection = _table_view(_facing_goal(distance, y))
    assert np.count_nonzero(classes == ORANGE) > 150  # the table's ghost colour is there
    sighting = detect_ball(classes, blobs, projection)
    assert sighting.circle is not None  # it looks like a ball of some size ...
    assert not sighting.percept.seen  # ... that would float above the carpet


def test_real_ball_before_the_goal_under_that_light_is_seen():
    x = GOAL.line_x - GOAL.sign * 2000.0
    scene = _facing_goal(2000.0, 200.0, ball=(x + GOAL.sign * 900.0, 250.0))
    percept = detect_ball(*_table_view(scene)).percept
    distance, bearing = polar_of(scene, *scene.ball)
    assert percept.seen
    assert abs(percept.distance / distance - 1.0) <= 0.15
    assert angle_error(percept.bearing, bearing) <= math.radians(2.0)
