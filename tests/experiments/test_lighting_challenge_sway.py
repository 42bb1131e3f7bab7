"""The challenger of `spqr challenge lighting` walks with the body sway of a match: its
camera (renderer or oracle) looks through the swayed camera and its joints tell it the
stance plus the sway its walk phase knows, as `spqr.experiments.match` does; `exact`
percepts are the visible truth, `oracle` ones the honest percept model's."""

import copy

import numpy as np

from spqr.experiments.lighting_challenge import CHALLENGER, ChallengeConfig, LightingChallenge
from spqr.representations.motion import JointAngles
from spqr.representations.percepts import BallPercept
from spqr.sim import state as S
from spqr.sim.oracle_config import OracleConfig
from spqr.sim.sway import sensed_stance
from spqr.sim.world import TICK


def test_the_camera_challengers_joints_tell_its_stance_and_the_sway_it_knows():
    challenge = LightingChallenge(ChallengeConfig(seed=3, segmenter="color_table",
                                                  schedule="constant", duration=2.0))
    swaying = 0
    for _ in range(45):
        believed = challenge.world.sway.believed[CHALLENGER].copy()
        challenge.step(False)
        joints = challenge.agent.blackboard[JointAngles]
        expected = sensed_stance(challenge.camera.stance, believed)
        assert (joints.body_height, joints.body_pitch, joints.body_roll) == expected
        swaying += bool(np.any(believed != 0.0))
    assert swaying > 10  # it walked to the ball, swaying


def oracle_ball(challenge: LightingChallenge, swayed: bool) -> BallPercept:
    """The ball a copy of the challenge's oracle (and its random state) gives the challenger
    this frame, through its swayed camera or through a still one."""
    world = challenge.world
    on = np.flatnonzero(world.robots[:, S.POSTURE] != S.POSTURE_PENALIZED)
    heads = np.array([world.slots[i].head for i in on]).reshape(-1, 3)
    row = np.flatnonzero(on == CHALLENGER)[:1]
    sway = ({"sway": world.sway.offsets[on][row], "believed": world.sway.believed[on][row]}
            if swayed else {})
    oracle, rng = copy.deepcopy(challenge.oracle), copy.deepcopy(challenge.oracle_rng)
    return oracle.perceive_team(np.ascontiguousarray(world.robots[on][:, [S.X, S.Y, S.TH]]),
                                heads[row], world.ball_position,
                                world.robots[on, S.TEAM].astype(np.int64), rng, observers=row,
                                ids=on, time=world.tick * TICK, **sway)[0].ball


def test_the_oracle_challenger_sees_through_its_swayed_camera():
    challenge = LightingChallenge(ChallengeConfig(seed=3, segmenter="oracle",
                                                  schedule="constant", duration=3.0))
    moved = 0
    for _ in range(80):
        swayed, still = oracle_ball(challenge, True), oracle_ball(challenge, False)
        challenge.step(False)
        seen = challenge.agent.blackboard[BallPercept]
        assert (seen.seen, seen.x, seen.y) == (swayed.seen, swayed.x, swayed.y)
        moved += swayed.seen and (swayed.x, swayed.y) != (still.x, still.y)
    assert moved > 10  # the sway moved the ball it saw


def test_the_exact_challenger_sees_the_visible_truth_the_oracle_challenger_its_model():
    exact, honest = (LightingChallenge(ChallengeConfig(seed=3, segmenter=name,
                                                       schedule="constant", duration=2.0))
                     for name in ("exact", "oracle"))
    assert exact.oracle.config == OracleConfig.exact() and honest.oracle.config == OracleConfig()
    assert exact.camera is None and exact.team == honest.team == "spqr"
