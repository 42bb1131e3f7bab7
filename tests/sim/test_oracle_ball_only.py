"""An observer that reads only its ball (`perceive_team`'s ball_only, the baseline team) gets
the very ball the full oracle gives it, frame after frame, with persistence, bursts, tails and
confusions on; nothing else of it changes what the other observers perceive."""

import math
from dataclasses import replace

import numpy as np
import pytest

from spqr.representations.percepts import LandmarkPercept, LinePercept, RobotPercept
from spqr.sim.oracle import Oracle
from spqr.sim.oracle_config import OracleConfig

PERIOD = 1.0 / 30.0
ONLY = np.array([True, False, True, True, False, True, False, True])


def frames(oracle, ball_only, seed, n=300):
    """n frames of 8 robots milling about a ball in the middle (each looking near it)."""
    rng, scene = np.random.default_rng(seed), np.random.default_rng(seed + 1)
    teams = np.arange(8) // 4
    out = []
    for k in range(n):
        robots = np.column_stack([scene.uniform(-1500, 1500, 8), scene.uniform(-1200, 1200, 8),
                                  scene.uniform(-math.pi, math.pi, 8)])
        heads = np.column_stack([scene.uniform(-0.9, 0.0, 8), scene.uniform(-1.0, 1.0, 8),
                                 scene.uniform(0.0, 0.3, 8)])
        ball = (scene.uniform(-800, 800), scene.uniform(-600, 600))
        out.append(oracle.perceive_team(robots, heads, ball, teams, rng, time=k * PERIOD,
                                        ball_only=ball_only))
    return out


@pytest.mark.parametrize("config", [OracleConfig(), replace(OracleConfig(), red_as_ball=0.5)],
                         ids=["honest", "red as ball"])
def test_ball_only_observers_get_the_full_oracles_ball(config):
    full, part = frames(Oracle(config), None, 31), frames(Oracle(config), ONLY, 31)
    seen = 0
    for whole, some in zip(full, part, strict=True):
        for m, (a, b) in enumerate(zip(whole, some, strict=True)):
            assert a.ball == b.ball
            seen += a.ball.seen
            if ONLY[m]:
                assert b.landmarks == LandmarkPercept() and b.lines == LinePercept()
                assert b.robots == RobotPercept()
            else:
                assert a == b
    assert seen > 100  # the ball is seen in some of the 2400 observer-frames (156 honest)
