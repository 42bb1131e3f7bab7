"""Scenario: the baseline team with Monte Carlo localization, on the simulator's percepts.

The pose each robot believes (`RobotPose` on its blackboard) is compared with the truth
(`GroundTruthPose`, which only the test reads). Bounds are wide on purpose (BENCHMARKS.md):
a broken filter is off by metres, a working one by a few centimetres.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from spqr.experiments.match import Match, MatchConfig
from spqr.representations.game import GamePhase, Penalty
from spqr.representations.modeling import GroundTruthPose, ParticleCloud, RobotPose
from spqr.sim import state as S

BOUND = 300.0  # mm
RED = range(4)  # the baseline_mcl robots are the first four


def error(match: Match, i: int) -> float:
    bb = match.agents[i].blackboard
    pose, truth = bb[RobotPose], bb[GroundTruthPose]
    return math.hypot(pose.x - truth.x, pose.y - truth.y)


def on_field(match: Match, i: int) -> bool:
    return match.world.robots[i, S.POSTURE] != S.POSTURE_PENALIZED


def play(match: Match, seconds: float) -> list[list[float]]:
    """Step `seconds` of simulated time; per frame, the error of every red robot on the field."""
    out = []
    for _ in range(round(30 * seconds)):
        match.step(record=False)
        out.append([error(match, i) for i in RED if on_field(match, i)])
    return out


def until_playing(match: Match) -> None:
    while match.referee.state.phase is not GamePhase.PLAYING:
        match.step(record=False)


@pytest.mark.parametrize("seed", [1, 2])
def test_a_seeded_match_keeps_the_localization_error_small(seed):
    match = Match(MatchConfig(seed=seed, half_duration=45.0, halves=1,
                              teams=("baseline_mcl", "baseline")))
    until_playing(match)
    errors = np.concatenate(play(match, 40.0))
    # under the honest simulator (persisting percept errors, confusions, the measured walk
    # and odometry scales, the body sway) with the oracle's rates measured from the camera
    # pipeline (fba6fa4) seeds 1 / 2 measured mean 109 / 198 mm, median 61 / 97 mm, 95th
    # percentile 384 / 503 mm (seed 3, not asserted: 52 / 35 / 143 mm); the bounds are about
    # twice the worse seed. Before, the hand-set oracle counted the sway twice (its 0.3 s
    # noise and the swayed camera): mean 328 / 246 mm, median 131 / 117 mm under the sway,
    # 215 mm on seed 1 at 2922434. The ideal simulator gives ~20 mm; issue #12's target is
    # <= 60 mm.
    assert errors.mean() < 400.0 and np.median(errors) < 200.0
    assert np.percentile(errors, 95) < 1000.0


def test_robot_pose_is_published_with_a_particle_cloud():
    match = Match(MatchConfig(seed=3, half_duration=10.0, halves=1,
                              teams=("baseline_mcl", "baseline")))
    until_playing(match)
    play(match, 2.0)
    bb = match.agents[1].blackboard
    cloud, pose = bb[ParticleCloud], bb[RobotPose]
    assert cloud.particles.shape == (50, 3) and cloud.covariance.shape == (3, 3)
    assert pose.valid and 0.0 < pose.deviation < 300.0
    assert ParticleCloud.from_dict(cloud.to_dict()).particles.shape == (50, 3)


def kidnap_recovery(seed: int, limit: float) -> float:
    """Seconds robot 2 needs to find itself after being carried to the farthest quarter."""
    match = Match(MatchConfig(seed=seed, half_duration=60.0, halves=1,
                              teams=("baseline_mcl", "baseline")))
    until_playing(match)
    play(match, 5.0)
    i = 2
    x, y, theta = match.world.robots[i, [S.X, S.Y, S.TH]]
    far = max(((1500.0, 900.0), (-1500.0, -900.0), (1500.0, -900.0), (-1500.0, 900.0)),
              key=lambda p: math.hypot(p[0] - x, p[1] - y))
    match.world.place_robot(i, *far, theta + 2.0)  # odometry does not see it
    believed = match.agents[i].blackboard[RobotPose]
    assert math.hypot(believed.x - far[0], believed.y - far[1]) > 1500.0  # really lost
    return recovery_time(match, i, limit, FOUND)


# Found again: within half a metre for a second. The honest steady state is a few decimetres
# off (the seeded-match test), and a re-found robot often settles 300-450 mm off with a cloud
# of 10-30 mm deviation (seeds 7, 11, 12): BOUND would time those out as never found.
FOUND = 500.0  # mm


def test_kidnapped_robots_find_themselves_again_within_a_few_seconds():
    # five kidnaps of 2.1-2.8 m; measured 0.57 / 0.53 / 0.13 / 0.70 / 1.50 s (seeds 4-8; over
    # seeds 4-15 median 0.8 s, slowest 3.0 s). Bisected: the former test (three kidnaps to
    # under BOUND for a second) timed out on a third of the seeds already at dc2d54f (seeds
    # 4-15: 12, 13, 15), its seeds 4-6 passed by their draw; 470ef88 drew each match's MCL
    # stream from the match seed (seeds 4-6: 3.5 / 3.8 / 4.1 s), 3a0bc7a's contacts moved
    # the robots (5 and 6 timed out), and with the measured oracle (fba6fa4) a robot may
    # find itself in the kidnap's own frame, which the former check took for not lost.
    times = [kidnap_recovery(seed, limit=6.0) for seed in (4, 5, 6, 7, 8)]
    assert np.median(times) < 2.0 and max(times) < 5.0


def test_a_penalized_robot_localizes_again_after_its_return(tmp_path):
    rules = tmp_path / "rules.toml"
    rules.write_text("[rules]\npenalty_time = 4.0\n")
    match = Match(MatchConfig(seed=5, half_duration=60.0, halves=1, rules=rules,
                              teams=("baseline_mcl", "baseline")))
    until_playing(match)
    play(match, 3.0)
    i = 1
    match.referee.box.remove(i, Penalty.PLAYER_PUSHING)  # published at the end of a frame
    match.step(record=False)
    while not on_field(match, i):
        match.step(record=False)
        if not on_field(match, i):
            assert not match.agents[i].blackboard[RobotPose].valid
    assert recovery_time(match, i, limit=6.0) < 4.0


def recovery_time(match: Match, i: int, limit: float, bound: float = BOUND) -> float:
    """Seconds until robot i's error is under `bound` for one whole second."""
    good = 0
    for k in range(round(30 * limit)):
        match.step(record=False)
        good = good + 1 if error(match, i) < bound else 0
        if good >= 30:
            return (k + 1 - 30) / 30
    return math.inf


def test_after_half_time_the_robots_localize_in_their_turned_team_frame():
    match = Match(MatchConfig(seed=6, half_duration=15.0, halves=2,
                              teams=("baseline_mcl", "baseline")))
    while match.referee.state.first_half:
        match.step(record=False)
    until_playing(match)
    errors = np.concatenate(play(match, 10.0))
    assert errors.mean() < BOUND
