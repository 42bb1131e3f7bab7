"""Head control: gaze hits the target on the shared head chain, limits hold, runs with walk."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from spqr.control.head import HeadController, Scan, _gaze, look_at
from spqr.control.joint import HEAD, HIGH, LOW, MAX_SPEED, RateLimiter, speeds
from spqr.control.motion import MotionEngine
from spqr.control.walk import WalkEngine, WalkRequest, stance

HEIGHT, PITCH = 110.0, math.radians(8.8)


@settings(max_examples=60, deadline=None)
@given(st.floats(250, 3000), st.floats(-1.2, 1.2), st.floats(0, 400))
def test_look_at_centres_reachable_targets_in_the_image(distance, bearing, height):
    target = np.array([distance * math.cos(bearing), distance * math.sin(bearing), height])
    tilt, pan, nod = look_at(tuple(target), HEIGHT, PITCH)
    assume(nod < HIGH[HEAD][2] - 1e-6 and tilt > LOW[HEAD][0] + 1e-6)  # reachable only
    assume(abs(pan) < HIGH[HEAD][1] - 1e-6)
    err = _gaze(pan, tilt + nod, HEIGHT, PITCH, target)
    assert np.max(np.abs(err)) < 1e-3


@settings(max_examples=60, deadline=None)
@given(st.floats(-3000, 3000), st.floats(-3000, 3000), st.floats(-100, 1000))
def test_look_at_never_leaves_the_head_limits(x, y, z):
    angles = look_at((x, y, z), HEIGHT, PITCH)
    assert np.all(angles >= LOW[HEAD] - 1e-12) and np.all(angles <= HIGH[HEAD] + 1e-12)


def test_scan_sweeps_the_pan_range_at_beacon_height():
    head = HeadController(HEIGHT, PITCH)
    head.start_scan(Scan(period=2.0))
    pans = [head.step(0.008)[1] for _ in range(250)]
    assert max(pans) > math.radians(70) and min(pans) < -math.radians(70)


def test_head_tracks_the_ball_while_the_legs_walk_unchanged():
    motion = MotionEngine()
    plain = WalkEngine(motion.gaits["normal"])
    servo = RateLimiter(stance(motion.gaits["normal"]))
    frames, walk_only = [], []
    for i in range(250):
        motion.head.track_ball(600.0, 300.0 - 2.0 * i)
        frames.append(motion.step(WalkRequest(150, 0, 0)))
        walk_only.append(servo(plain.step(WalkRequest(150, 0, 0))))
    frames = np.array(frames)
    assert np.allclose(frames[50:, :12], np.array(walk_only)[50:, :12], atol=1e-6)
    want = look_at((600.0, 300.0 - 2.0 * 249, 42.0), HEIGHT, motion.head.body_pitch)
    assert frames[-1, HEAD] == pytest.approx(want, abs=0.02)
    assert np.all(speeds(frames) <= MAX_SPEED + 1e-9)
