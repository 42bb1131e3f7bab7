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


def test_camera_percepts_come_from_each_robots_own_perception():
    """With camera perception the oracle gives nothing: each robot segments its image and
    finds the ball where it truly is (relative distance within 15 %, bearing 3 deg). In the
    ideal world: the honest body sway tilts the true camera away from the stance the robot
    projects through (seed 3: a ball 1.95 m away read 1.58 m, 19 % short)."""
    import math

    from spqr.field import Pose2D
    from spqr.representations.perception import SegmentedImage
    from spqr.representations.percepts import BallPercept
    from spqr.sim import state as S

    match = Match(MatchConfig(seed=3, half_duration=1.0, halves=1, perception="camera",
                              players_per_team=2, fidelity="ideal"))
    checked = 0
    for _ in range(40):
        ball = match.world.ball_position  # where it is when the robots look
        poses = match.world.robots[:, [S.X, S.Y, S.TH]].copy()
        match.step(record=False)
        for agent, pose in zip(match.agents, poses, strict=True):
            assert agent.blackboard[SegmentedImage].classes.shape == (160, 208)
            seen = agent.blackboard[BallPercept]
            if seen.seen:
                lx, ly = Pose2D(*pose).to_local(*ball)
                assert abs(seen.distance / math.hypot(lx, ly) - 1) < 0.15
                assert abs(math.remainder(seen.bearing - math.atan2(ly, lx), math.tau)) < 0.05
                checked += 1
    assert checked >= 20


def test_header_and_summary_say_how_each_robot_saw():
    """The spqr team's [camera] table segments dynamically, the baseline's default is the
    colour table; with oracle percepts nothing segments."""
    camera = Match(MatchConfig(seed=3, half_duration=1.0, halves=1, perception="camera",
                               teams=("spqr", "baseline"), players_per_team=1))
    assert [(r["percepts"], r["segmenter"]) for r in camera.header()["robots"]] == [
        ("camera", "dynamic"), ("camera", "color_table")]
    oracle = Match(MatchConfig(seed=3, half_duration=1.0, halves=1, players_per_team=1))
    assert [(r["percepts"], r["segmenter"]) for r in oracle.stats.rows()] == [("oracle", None)] * 2


def test_camera_match_is_the_same_on_one_thread_and_on_two(monkeypatch):
    """Render and sight run on two threads (SPQR_RENDER_THREADS): each robot's image and
    percepts depend on its own camera alone, so the match is the same frame for frame."""
    import json

    from spqr.representations.percepts import BallPercept, LinePercept

    def play(threads: str) -> tuple[list[str], list[str]]:
        monkeypatch.setenv("SPQR_RENDER_THREADS", threads)
        match = Match(MatchConfig(seed=5, half_duration=1.0, halves=1, perception="camera",
                                  teams=("spqr", "baseline"), players_per_team=2))
        assert (match.sight_crew.workers if match.sight_crew else 1) == int(threads)
        records, percepts = [], []
        for _ in range(24):
            records.append(json.dumps(match.step(), sort_keys=True))
            percepts += [repr((a.blackboard[BallPercept], a.blackboard[LinePercept]))
                         for a in match.agents]
        return records, percepts

    one, two = play("1"), play("2")
    assert one == two
    assert any("seen=True" in p for p in one[1])  # the robots do see, so the test compares sight
