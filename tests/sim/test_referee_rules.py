"""The referee's rule parameters, placement geometry, published state and determinism."""

import math

import numpy as np
import pytest

from spqr.core.errors import ConfigError
from spqr.field import FIELD
from spqr.representations.game import GamePhase, GameState, RefereeEvent, TeamColor
from spqr.representations.motion import MotionRequest, MotionType
from spqr.sim.fouls import FoulWatch
from spqr.sim.placement import (
    ball_out,
    in_field,
    kickoff_spot,
    legal_for_kickoff,
    return_spot,
    throw_in_point,
)
from spqr.sim.referee import Referee, Rules
from spqr.sim.world import TICK, StepEvents, World

RED, BLUE = TeamColor.RED, TeamColor.BLUE


def world_of(*robots, seed=0):
    world = World([(team, number) for team, number, *_ in robots], np.random.default_rng(seed))
    for i, (_, _, x, y, th) in enumerate(robots):
        world.place_robot(i, x, y, th)
    return world


# --- rules from TOML -----------------------------------------------------------------------

def test_rules_load_from_a_toml_table(tmp_path):
    path = tmp_path / "rules.toml"
    path.write_text("[rules]\nhalf_duration = 300\nready_time = 45.0\nfirst_kickoff = 'blue'\n")
    rules = Rules.load(path)
    assert (rules.half_duration, rules.ready_time, rules.first_kickoff) == (300.0, 45.0, "blue")
    assert rules.penalty_time == 30.0


def test_an_unknown_rule_names_the_file_and_the_key(tmp_path):
    path = tmp_path / "rules.toml"
    path.write_text("[rules]\nhalf_time = 300\n")
    with pytest.raises(ConfigError, match=r"rules\.toml: \[rules\]: unknown key 'half_time'"):
        Rules.load(path)


@pytest.mark.parametrize("table, message", [
    ("first_kickoff = 'green'", "first_kickoff"), ("ready_time = 0", "ready_time"),
    ("penalty_time = 'long'", "penalty_time"), ("halves = 0", "halves"),
    ("set_time = -1.0", "set_time"),
])
def test_bad_rule_values_are_config_errors(tmp_path, table, message):
    path = tmp_path / "rules.toml"
    path.write_text(f"[rules]\n{table}\n")
    with pytest.raises(ConfigError, match=message):
        Rules.load(path)


# --- ball out and throw-in points ----------------------------------------------------------

@pytest.mark.parametrize("ball, kicker_attacks, point", [
    ((1000, 1900), +1, (-2300, 800)), ((1000, 1900), -1, (2300, 800)),
    ((-1000, -1900), +1, (-2300, -800)), ((2800, 700), +1, (-2300, 800)),
    ((2800, -700), -1, (2300, -800)), ((-2800, 700), None, (-2300, 800)),
])
def test_the_throw_in_point_is_on_the_exit_side_in_the_kickers_half(ball, kicker_attacks, point):
    assert throw_in_point(FIELD, *ball, kicker_attacks) == point


@pytest.mark.parametrize("ball, out", [
    ((0, 1800 + 12.5 + 42.1), True), ((0, 1800 + 12.5 + 41.9), False),
    ((2700 + 12.5 + 42.1, 450), True), ((2700 + 12.5 + 42.1, 350), False),  # in the goal
    ((-2700 - 60, -1000), True), ((2000, 0), False),
])
def test_the_ball_is_out_only_when_wholly_beyond_the_line(ball, out):
    assert ball_out(FIELD, *ball) is out


# --- foul geometry -------------------------------------------------------------------------

@pytest.mark.parametrize("y, leaving", [(1864.0, False), (1866.0, True)])
def test_leaving_the_field_means_all_four_paws_beyond_the_line(y, leaving):
    world = world_of((RED, 2, 0.0, y, math.pi / 2))
    fouls = FoulWatch(world, Rules()).judge(np.array([-1.0]), 0, 4)
    assert bool(fouls) is leaving


# --- the published state -------------------------------------------------------------------

def test_the_game_state_and_events_round_trip_through_plain_data():
    world = world_of((RED, 1, -2450, 0, 0), (BLUE, 2, 0, 1500, math.pi / 2))
    referee = Referee(world, Rules(), phase=GamePhase.PLAYING)
    for _ in range(60):
        world.command(1, MotionRequest(MotionType.WALK, 300.0), 5 * TICK)
        referee.update(world.step(5), 5 * TICK)
    state = referee.state
    assert state.team(BLUE).player(2).penalty.value == "leaving_the_field"
    assert GameState.from_dict(state.to_dict()) == state
    assert [RefereeEvent.from_dict(e.to_dict()) for e in referee.events] == referee.events


def test_update_returns_the_live_state_and_stops_when_finished():
    world = world_of((RED, 2, -500, 0, 0))
    referee = Referee(world, Rules(half_duration=1.0, halves=1), phase=GamePhase.PLAYING)
    state = referee.update(world.step(5), 5 * TICK)
    assert state is referee.state
    while not referee.finished:
        referee.update(world.step(5), 5 * TICK)
    events = len(referee.events)
    referee.update(world.step(5), 5 * TICK)
    assert len(referee.events) == events and referee.state.secs_remaining == 0.0


def test_a_world_without_blue_robots_still_publishes_both_teams():
    referee = Referee(world_of((RED, 1, -2450, 0, 0), (RED, 2, -500, 0, 0)))
    assert [len(t.players) for t in referee.state.teams] == [2, 0]


def test_the_referee_is_deterministic():
    def play(seed):
        world = world_of((RED, 2, -300, 0, 0), (BLUE, 2, 300, 40, math.pi), seed=seed)
        referee = Referee(world, Rules(half_duration=20.0, ready_time=2.0))
        for k in range(1200):
            n = (k + 1) * 25 // 6 - k * 25 // 6
            for i, speed in enumerate((350.0, 250.0)):
                request = MotionRequest(MotionType.WALK, speed, 0.0, 0.4 * (i - 0.5))
                world.command(i, request, n * TICK)
            referee.update(world.step(n), n * TICK)
        return [e.to_dict() for e in referee.events], referee.state.to_dict()
    assert play(4) == play(4)


def test_a_goal_outside_playing_does_not_count():
    world = world_of((RED, 2, -500, 0, 0))
    referee = Referee(world, Rules(), phase=GamePhase.READY)
    referee.update(StepEvents(goal=1, ticks=4), 4 * TICK)
    assert [t.score for t in referee.state.teams] == [0, 0]


# --- placement spots -----------------------------------------------------------------------

@pytest.mark.parametrize("sign", [1, -1])
@pytest.mark.parametrize("kicking", [True, False])
@pytest.mark.parametrize("number", [1, 2, 3, 4])
def test_every_manual_kickoff_spot_is_legal(sign, kicking, number):
    world = world_of((RED, number, 0, 0, 0))
    world.place_robot(0, *kickoff_spot(world, 0, sign, kicking, [], Rules()))
    assert legal_for_kickoff(world, 0, sign, kicking)


@pytest.mark.parametrize("sign", [1, -1])
def test_a_returned_robot_stands_legally_inside_the_field(sign):
    world = world_of((BLUE, 3, 0, 0, 0))
    world.place_ball(800.0, 900.0)
    world.place_robot(0, *return_spot(world, 0, sign, Rules(), []))
    assert in_field(world, 0) and legal_for_kickoff(world, 0, sign, False)
    assert not FoulWatch(world, Rules()).judge(np.array([-float(sign)]), 0, 4)
