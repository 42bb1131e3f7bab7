"""Keyframe kicks and blocks: config loads, interpolation, mirroring, limits, the engine."""

import math

import numpy as np
import pytest

from spqr.control.actions import load_actions
from spqr.control.errors import ControlError, GaitConfigError
from spqr.control.gait import load_gait
from spqr.control.joint import MAX_SPEED, index, speeds, within_limits
from spqr.control.keyframe import Keyframe, KeyframeMotion
from spqr.control.motion import MotionEngine
from spqr.control.walk import WalkRequest, stance

ACTIONS = load_actions()
START = stance(load_gait("normal"))


def test_config_has_the_kicks_and_blocks_the_motion_request_names():
    from spqr.representations.motion import BlockType, KickType
    assert {("kick", k.value) for k in KickType} <= set(ACTIONS)
    assert {("block", b.value) for b in BlockType} <= set(ACTIONS)


@pytest.mark.parametrize("key", sorted(ACTIONS))
def test_every_action_stays_within_joint_and_speed_limits(key):
    frames = ACTIONS[key].motion.trajectory(START)
    assert within_limits(frames)
    assert np.all(speeds(frames) <= MAX_SPEED + 1e-9)


def test_keyframes_are_reached_and_unnamed_joints_hold():
    knee = index("lf_knee")
    motion = KeyframeMotion("t", (Keyframe(0.4, {"lf_knee": 1.0}), Keyframe(0.4, {"lf_knee": 1.2})))
    frames = motion.trajectory(START)
    assert frames[-1, knee] == pytest.approx(1.2)
    assert np.allclose(frames[:, index("rf_knee")], START[index("rf_knee")])
    assert len(frames) == 100


def test_mirrored_motion_swaps_sides_and_pans():
    right = ACTIONS["kick", "side_right"].motion
    left = ACTIONS["kick", "side_left"].motion
    assert right.frames[2].joints["rf_elevator"] == left.frames[2].joints["lf_elevator"]
    block_r, block_l = ACTIONS["block", "right"].motion, ACTIONS["block", "left"].motion
    assert block_r.frames[0].joints["head_pan"] == -block_l.frames[0].joints["head_pan"]


def test_kick_preconditions_are_mirrored_windows():
    left, right = ACTIONS["kick", "side_left"], ACTIONS["kick", "side_right"]
    x, y = left.window.centre
    assert left.applicable(x, y) and right.applicable(x, -y) and not right.applicable(x, y)
    assert ACTIONS["block", "center"].applicable(0.0, 0.0)


def test_motion_engine_plays_a_kick_then_walks_again():
    motion = MotionEngine()
    for _ in range(20):
        motion.step(WalkRequest(100, 0, 0))
    motion.start_action("kick", "forward")
    n = 0
    while motion.busy:
        motion.step(WalkRequest(100, 0, 0))
        n += 1
    assert n == len(ACTIONS["kick", "forward"].motion.trajectory(START))
    frame = motion.step(WalkRequest(100, 0, 0))
    assert within_limits(frame)


def test_unknown_action_names_the_known_ones():
    with pytest.raises(ControlError, match="kick.forward"):
        MotionEngine().start_action("kick", "bicycle")


def test_bad_keyframe_part_is_named(tmp_path):
    path = tmp_path / "a.toml"
    path.write_text("[kick.x]\n[[kick.x.frame]]\nduration = 0.1\nleftfoot = [0, 0, 0]\n")
    with pytest.raises(GaitConfigError, match="leftfoot"):
        load_actions(path)


def test_zero_duration_keyframe_is_refused():
    with pytest.raises(ControlError):
        Keyframe(0.0, {"lf_knee": math.radians(10)})


def test_motion_request_walks_kicks_and_reports_posture():
    from spqr.control.motion import execute
    from spqr.representations.motion import KickType, MotionRequest, MotionType, Posture

    motion = MotionEngine()
    walk = MotionRequest(motion=MotionType.WALK, vx=200.0, head_pan=0.3)
    for _ in range(125):
        _, info, odometry = execute(motion, walk)
    assert info.posture is Posture.WALKING and odometry.x > 100.0
    _, info, _ = execute(motion, MotionRequest(motion=MotionType.KICK, kick=KickType.SHORT))
    assert info.posture is Posture.KICKING and info.busy
    while info.busy:
        joints, info, _ = execute(motion, walk)
    assert within_limits(joints)


def test_goalkeeper_request_blocks_and_reports_blocking():
    from spqr.control.motion import execute
    from spqr.representations.motion import BlockType, MotionRequest, MotionType, Posture

    motion = MotionEngine()
    keeper = MotionRequest(motion=MotionType.WALK, gait="goalkeeper", vy=100.0)
    for _ in range(50):
        execute(motion, keeper)
    assert motion.walk.gait.name == "goalkeeper"
    block = MotionRequest(motion=MotionType.BLOCK, block=BlockType.LEFT, gait="goalkeeper")
    joints, info, _ = execute(motion, block)
    assert info.posture is Posture.BLOCKING
    frames = [joints]
    while info.busy:
        joints, info, _ = execute(motion, block)
        frames.append(joints)
    assert within_limits(np.array(frames))
    assert np.all(speeds(np.array(frames)) <= MAX_SPEED + 1e-9)
