"""`--perception camera`: every robot on the field gets its own rendered image each frame."""

import numpy as np

from spqr.experiments.match import Match, MatchConfig
from spqr.representations.camera import CameraImage


def test_every_robot_sees_its_own_fresh_image():
    match = Match(MatchConfig(seed=3, half_duration=1.0, halves=1, perception="camera"))
    for _ in range(45):  # INITIAL, then READY: robots walking to their positions
        match.step(record=False)
    now = (match.world.tick - 4) * 0.008  # the frame's start; the last frame had 4 or 5 ticks
    images = [agent.blackboard[CameraImage] for agent in match.agents]
    assert [image.robot for image in images] == list(range(8))
    assert all(abs(image.time - now) <= 0.009 for image in images)
    assert all(image.yuv.shape == (160, 208, 3) and image.yuv.dtype == np.uint8 for image in images)
    # eight different viewpoints give eight different pictures
    assert len({image.yuv.tobytes() for image in images}) == 8


def test_oracle_mode_renders_nothing():
    match = Match(MatchConfig(seed=3, half_duration=1.0, halves=1))
    match.step(record=False)
    assert match.camera is None
    assert match.agents[0].blackboard[CameraImage].robot == -1
