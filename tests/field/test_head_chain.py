"""The ERS-7 numbers and the head chain from joint angles to camera pose."""

import math

import numpy as np
import pytest

from spqr.field import ROBOT, CameraPose, camera_transform


def test_ers7_numbers_match_field_md():
    assert (ROBOT.camera_width, ROBOT.camera_height, ROBOT.camera_fps) == (208, 160, 30.0)
    assert math.degrees(ROBOT.fov_horizontal) == pytest.approx(56.9)
    assert math.degrees(ROBOT.fov_vertical) == pytest.approx(45.2)
    assert (ROBOT.body_length, ROBOT.body_width) == (240.0, 134.4)
    assert (ROBOT.shoulder_to_hip, ROBOT.leg_spacing) == (130.0, 125.0)
    assert (ROBOT.neck_tilt_x, ROBOT.neck_tilt_z, ROBOT.neck_length) == (67.5, 19.5, 80.0)
    assert (ROBOT.camera_forward, ROBOT.camera_up) == (81.06, 14.6)
    assert ROBOT.motion_frame == 0.008


def test_twenty_joints_with_the_head_limits_of_field_md():
    assert len(ROBOT.joint_names) == 20
    limits = ROBOT.joint_limits
    for name, (low, high) in {"head_tilt": (-75, 0), "head_pan": (-88, 88),
                              "head_nod": (-15, 45), "lf_knee": (-25, 122),
                              "rh_rotator": (-130, 115)}.items():
        assert math.degrees(limits[name].low) == pytest.approx(low)
        assert math.degrees(limits[name].high) == pytest.approx(high)


def test_camera_height_is_plausible_for_a_standing_ers7():
    cam = CameraPose.from_head(0.0, 0.0, 0.0)
    assert 150.0 < cam.z < 260.0
    assert 100.0 < cam.x < 250.0 and cam.y == pytest.approx(0.0)


def test_pan_turns_the_camera_yaw_the_same_way():
    for pan in (-1.0, -0.3, 0.3, 1.0):
        cam = CameraPose.from_head(0.0, pan, 0.0)
        assert math.copysign(1, cam.yaw) == math.copysign(1, pan)
        assert cam.yaw == pytest.approx(pan, abs=0.1)
        assert math.copysign(1, cam.y) == math.copysign(1, pan)


def test_tilt_lowers_the_camera_pitch_and_height():
    up, down = CameraPose.from_head(0.0, 0.0, 0.0), CameraPose.from_head(-0.6, 0.0, 0.0)
    assert down.pitch > up.pitch
    assert down.pitch - up.pitch == pytest.approx(0.6)
    assert down.z < up.z


def test_nod_raises_the_camera():
    assert CameraPose.from_head(0.0, 0.0, 0.4).pitch < CameraPose.from_head(0.0, 0.0, 0.0).pitch


def test_camera_transform_is_a_rigid_motion():
    t = camera_transform(-0.4, 0.7, 0.2)
    rot = t[:3, :3]
    np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(rot) == pytest.approx(1.0)
    np.testing.assert_array_equal(t[3], [0, 0, 0, 1])
