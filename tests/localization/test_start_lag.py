"""The body behind the odometry: a walk started from standing is believed to lag the walk
engine's count (MuJoCo's first steps lose ground), a walk under way follows it at once."""

import math

import numpy as np
import pytest

from spqr.experiments.fidelity import DEFAULT as DEFAULT_FIDELITY
from spqr.experiments.fidelity import preset_files
from spqr.localization.module import start_lag
from spqr.localization.motion import StartLag, odometry_delta
from spqr.localization.params import MclParams
from spqr.representations.game import TeamColor
from spqr.representations.modeling import PlayerIdentity
from spqr.representations.motion import MotionRequest, MotionType
from spqr.sim import state as S
from spqr.sim.params import SimParams
from spqr.sim.world import TICK, World

DT = 1 / 30
MATCH_SIM = SimParams.load(preset_files(DEFAULT_FIDELITY).get("sim_params"))  # a match's
TURN = (0.0, 0.0, 1.5 * DT)  # the odometry of a 1.5 rad/s turn, per frame


def test_a_turn_from_standing_is_believed_smaller_until_the_body_catches_up():
    lag = StartLag(0.12, 0.52)
    turned = [lag.body(TURN, DT)[2] for _ in range(90)]
    assert turned[0] == pytest.approx(TURN[2] * -math.expm1(-DT / 0.52))
    assert all(a < b for a, b in zip(turned[:20], turned[1:21], strict=True))  # catching up
    # 90 % of the turn after ln(10) x 0.52 s: from then on the odometry's own count
    caught = math.ceil(math.log(10.0) * 0.52 / DT)
    assert all(t == TURN[2] for t in turned[caught + 1:])
    assert 0.4 < sum(turned[:30]) / (30 * TURN[2]) < 0.6  # the first second: about half


def test_stopping_starts_the_lag_again():
    lag = StartLag(0.12, 0.52)
    for _ in range(90):
        lag.body(TURN, DT)
    assert lag.body((0.0, 0.0, 0.0), DT) == (0.0, 0.0, 0.0)
    assert lag.body(TURN, DT)[2] < 0.1 * TURN[2]


def test_without_lags_the_odometry_is_the_body():
    lag = StartLag(0.0, 0.0)
    assert all(lag.body((5.0, -1.0, 0.02), DT) == (5.0, -1.0, 0.02) for _ in range(5))


def turns(number: int, gait: str) -> tuple[float, float]:
    """A robot in the simulator turning as the keeper does, in short pulses from standing
    (0.4 s at 2.5 rad/s, then 0.6 s standing, five times): the true turn, and the turn the
    localization believes its body made (the odometry through player `number`'s start lag)."""
    world = World([(TeamColor.RED, number)], np.random.default_rng(3), MATCH_SIM)
    world.place_robot(0, 0.0, 0.0, 0.0)
    world.place_ball(0.0, 1500.0)
    lag = start_lag(MclParams(), PlayerIdentity(TeamColor.RED, number))
    frame = 4 * TICK
    last, believed, true = world.odometry(0), 0.0, 0.0
    for k in range(5 * 30):
        omega = 2.5 if k % 30 < 12 else 0.0
        before = world.robots[0, S.TH]
        for _ in range(4):
            world.command(0, MotionRequest(MotionType.WALK, 0.0, 0.0, omega, gait=gait), TICK)
            world.step(1)
        true += math.remainder(world.robots[0, S.TH] - before, math.tau)
        odometry = world.odometry(0)
        believed += lag.body(odometry_delta(last, odometry), frame)[2]
        last = odometry
    return true, believed


def test_the_keeper_believes_the_turns_of_its_goalkeeper_gait():
    """The goalkeeper pose follows its walk engine at once (configs/motion_calibration.toml:
    no lag); with the normal gait's 0.52 s the keeper believed each short turn 0.3 rad
    smaller than it was (0.4 rad of 0.67 here), its heading drifted and its pose went invalid for 3.4 s in
    `test_soccer_team`'s match (seed 3, docs/plans.md). A field player's normal gait lags."""
    true, believed = turns(1, "goalkeeper")
    assert believed == pytest.approx(true, rel=0.1)
    true, believed = turns(2, "normal")
    assert believed == pytest.approx(true, rel=0.1)
