"""Camera geometry: intrinsics from the ERS-7 FOV, image point <-> ray <-> ground point."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from spqr.field import ROBOT, Pose2D
from spqr.field.camera import (
    CameraIntrinsics,
    camera_pose,
    global_to_pixel,
    ground_to_pixel,
    horizon_v,
    pixel_to_ground,
    pixel_to_ray,
)
from spqr.sim.visibility import LN_CU, LN_CV, LN_FU, LN_FV, camera_in_world, chain_array, lens_array

INTR = CameraIntrinsics.of(ROBOT)

heads = st.tuples(st.floats(-1.3, 0.0), st.floats(-1.5, 1.5), st.floats(-0.26, 0.78))
poses = st.builds(Pose2D, st.floats(-2700, 2700), st.floats(-1800, 1800),
                  st.floats(-math.pi, math.pi))


def test_the_image_edges_are_at_half_the_field_of_view():
    left = pixel_to_ray(0.0, INTR.cv, INTR)
    top = pixel_to_ray(INTR.cu, 0.0, INTR)
    assert math.atan2(left[1], left[0]) == pytest.approx(ROBOT.fov_horizontal / 2)
    assert math.atan2(top[2], top[0]) == pytest.approx(ROBOT.fov_vertical / 2)
    assert (INTR.width, INTR.height) == (208, 160)


def test_projection_agrees_with_the_oracle_kernel():
    pose, head = Pose2D(300.0, -200.0, 0.7), (-0.4, 0.3, 0.1)
    cam = camera_pose(pose, head)
    world = camera_in_world(pose.x, pose.y, pose.theta, *head, chain_array(ROBOT))
    assert np.allclose(cam[:3, :4], world, atol=1e-9)
    lens = lens_array(ROBOT, 50.0)
    point = np.array([900.0, 250.0, 40.0])
    q = (point - cam[:3, 3]) @ cam[:3, :3]
    u, v, front = global_to_pixel(point, cam, INTR)
    assert front
    assert u == pytest.approx(lens[LN_CU] - lens[LN_FU] * q[1] / q[0])
    assert v == pytest.approx(lens[LN_CV] - lens[LN_FV] * q[2] / q[0])


@given(poses, heads, st.floats(0.5, 207.5), st.floats(0.5, 159.5))
def test_pixel_to_ground_to_pixel_round_trips_within_a_pixel(pose, head, u, v):
    cam = camera_pose(pose, head)
    ground, hits = pixel_to_ground(u, v, cam, INTR)
    if not hits or np.hypot(*(ground - cam[:2, 3])) > 20000.0:
        return  # at or above the horizon: no ground point (or one too far to matter)
    u2, v2, front = ground_to_pixel(ground, cam, INTR)
    assert front
    assert math.hypot(u2 - u, v2 - v) < 1.0


@given(poses, heads, st.floats(-3000, 3000), st.floats(-2000, 2000))
def test_ground_to_pixel_to_ground_round_trips(pose, head, x, y):
    cam = camera_pose(pose, head)
    u, v, front = ground_to_pixel(np.array([x, y]), cam, INTR)
    if not front or not (0 <= u <= 208 and 0 <= v <= 160):
        return
    ground, hits = pixel_to_ground(u, v, cam, INTR)
    assert hits
    assert np.allclose(ground, (x, y), atol=1e-6 * max(1.0, math.hypot(x - pose.x, y - pose.y)))


def test_rows_above_the_horizon_see_no_ground():
    cam = camera_pose(Pose2D(), (0.0, 0.0, 0.3))
    h = float(horizon_v(104.0, cam, INTR))
    assert 0.0 < h < 160.0
    assert not pixel_to_ground(104.0, h - 2.0, cam, INTR)[1]
    assert pixel_to_ground(104.0, h + 2.0, cam, INTR)[1]


def test_looking_down_sees_the_ground_just_ahead_of_the_robot():
    cam = camera_pose(Pose2D(), (-0.9, 0.0, 0.0))
    ground, hits = pixel_to_ground(INTR.cu, INTR.cv, cam, INTR)
    assert hits and 0.0 < ground[0] < 400.0 and abs(ground[1]) < 1e-6
