"""The compiled camera geometry of the oracle: head chain, frustum, occlusion, clipping."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spqr.field import ROBOT, camera_transform
from spqr.sim.visibility import (
    camera_in_world,
    chain_array,
    clip_segment,
    ground_half_planes,
    head_chain,
    in_image,
    lens_array,
    occluded,
    to_camera,
)

CHAIN, LENS = chain_array(ROBOT), lens_array(ROBOT, 10.0)
BOX = np.array([240.0, 134.4, 250.0])


@settings(max_examples=100, deadline=None, derandomize=True)
@given(st.floats(-1.31, 0.0), st.floats(-1.54, 1.54), st.floats(-0.26, 0.79))
def test_compiled_head_chain_equals_the_field_models_camera_transform(tilt, pan, nod):
    np.testing.assert_allclose(head_chain(tilt, pan, nod, CHAIN),
                               camera_transform(tilt, pan, nod)[:3], atol=1e-9)


def test_camera_in_world_places_the_head_chain_at_the_body_pose():
    world = camera_in_world(1000.0, -500.0, math.pi / 2, 0.0, 0.0, 0.0, CHAIN)
    local = camera_transform(0.0, 0.0, 0.0)
    assert world[0, 3] == pytest.approx(1000.0 - local[1, 3])
    assert world[1, 3] == pytest.approx(-500.0 + local[0, 3])
    assert world[2, 3] == pytest.approx(local[2, 3])


def test_the_optical_axis_is_in_the_image_and_the_image_corners_bound_it():
    world = camera_in_world(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, CHAIN)
    axis = world[:, 3] + 1000.0 * world[:, 0]
    assert in_image(*to_camera(world, *axis), LENS)
    tan_h, tan_v = math.tan(ROBOT.fov_horizontal / 2), math.tan(ROBOT.fov_vertical / 2)
    inside = world[:, 3] + 1000.0 * (world[:, 0] + 0.99 * tan_h * world[:, 1]
                                     + 0.99 * tan_v * world[:, 2])
    outside = world[:, 3] + 1000.0 * (world[:, 0] + 1.01 * tan_h * world[:, 1])
    assert in_image(*to_camera(world, *inside), LENS)
    assert not in_image(*to_camera(world, *outside), LENS)


def test_a_robot_box_blocks_sight_lines_through_it_but_not_over_it():
    world = camera_in_world(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, CHAIN)
    robots = np.array([[800.0, 0.0, 0.3]])
    # cos, sin of the heading and whether the body is in the view cone (`occluded` reads all three)
    trig = np.array([[math.cos(0.3), math.sin(0.3), 1.0]])
    assert occluded(world, 2000.0, 0.0, 42.0, robots, trig, -1, -1, BOX)
    assert not occluded(world, 2000.0, 0.0, 1500.0, robots, trig, -1, -1, BOX)
    assert not occluded(world, 2000.0, 600.0, 42.0, robots, trig, -1, -1, BOX)
    assert not occluded(world, 500.0, 0.0, 42.0, robots, trig, -1, -1, BOX)  # in front
    assert not occluded(world, 2000.0, 0.0, 42.0, robots, trig, 0, -1, BOX)  # skipped
    outside_cone = np.array([[math.cos(0.3), math.sin(0.3), 0.0]])
    assert not occluded(world, 2000.0, 0.0, 42.0, robots, outside_cone, -1, -1, BOX)


def test_clipping_keeps_exactly_the_visible_part_of_a_ground_segment():
    world = camera_in_world(0.0, 0.0, 0.0, -0.3, 0.0, 0.0, CHAIN)
    planes = ground_half_planes(world, LENS)
    t0, t1 = clip_segment(-3000.0, 0.0, 3000.0, 0.0, planes, 0.0, 0.0, 2500.0)
    assert 0.5 < t0 < t1 <= 1.0
    for t in np.linspace(0.0, 1.0, 101):
        x = -3000.0 + 6000.0 * t
        visible = in_image(*to_camera(world, x, 0.0, 0.0), LENS) and abs(x) <= 2500.0
        if abs(t - t0) > 1e-6 and abs(t - t1) > 1e-6:
            assert visible == (t0 <= t <= t1)


def test_a_segment_behind_the_camera_clips_to_nothing():
    world = camera_in_world(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, CHAIN)
    t0, t1 = clip_segment(-2000.0, -500.0, -2000.0, 500.0, ground_half_planes(world, LENS),
                          0.0, 0.0, 2500.0)
    assert t0 > t1
