"""A short scripted 4 v 4 match: what a coach checks in the log after a full game."""

import math

import pytest
from harness import BLUE, RED, go_to, make_world, of_kind, run, striker

from spqr.representations.game import GamePhase, Penalty
from spqr.representations.motion import MotionRequest, Posture
from spqr.sim.placement import KICKOFF_SPOTS, legal_for_kickoff
from spqr.sim.referee import Referee, Rules

RULES = Rules(half_duration=45.0, ready_time=8.0, set_time=1.0, penalty_time=10.0)


def scripted_team(i, world, state):
    """Keepers guard their goal, field players chase the ball; READY: walk to the spots."""
    slot = world.slots[i]
    team = state.team(slot.team)
    sign = team.attack_sign
    if state.phase is GamePhase.READY:
        x, y = KICKOFF_SPOTS[state.kickoff_team is slot.team][slot.number]
        return go_to(sign * x, sign * y, 0.0 if sign > 0 else math.pi)(i, world, state)
    if state.phase is not GamePhase.PLAYING:
        return MotionRequest()
    if slot.number == 1:
        return go_to(-sign * 2450, 0.4 * world.ball_position[1], 0.0 if sign > 0 else math.pi,
                     gait="goalkeeper")(i, world, state)
    return striker((sign * 2700.0, 0.0))(i, world, state)


@pytest.fixture(scope="module")
def match():
    world = make_world([(team, n, 0, 0, 0) for team in (RED, BLUE) for n in (1, 2, 3, 4)], seed=11)
    referee = Referee(world, RULES)
    checks = {"set_illegal": 0, "mismatch": 0}

    def watch(world, referee):
        state = referee.state
        for i, slot in enumerate(world.slots):
            out = state.team(slot.team).player(slot.number).penalty is not Penalty.NONE
            checks["mismatch"] += out != (world.posture(i) is Posture.PENALIZED)
            if state.phase is GamePhase.SET and not out:
                kicking = slot.team is state.kickoff_team
                checks["set_illegal"] += not legal_for_kickoff(world, i, referee.attack_sign(i),
                                                               kicking)
        return False

    events = run(world, referee, scripted_team, 200.0, until=watch)
    return world, referee, events, checks


def test_the_match_runs_to_the_end(match):
    _, referee, events, _ = match
    assert referee.finished
    assert len(of_kind(events, "half_time")) == 1


def test_the_score_is_the_count_of_goals(match):
    _, referee, events, _ = match
    goals = of_kind(events, "goal")
    for team in referee.state.teams:
        assert team.score == sum(g.team is team.color for g in goals)


def test_every_robot_in_set_stands_legally(match):
    assert match[3]["set_illegal"] == 0


def test_the_published_penalties_match_the_robots_taken_off(match):
    assert match[3]["mismatch"] == 0


def test_every_penalised_robot_returns_after_its_time_or_at_half_time(match):
    _, referee, events, _ = match
    half_times = [e.time for e in of_kind(events, "half_time")]
    for penalty in of_kind(events, "penalty"):
        back = [e for e in of_kind(events, "return")
                if (e.team, e.player) == (penalty.team, penalty.player) and e.time > penalty.time]
        if not back:  # still out when the match ended
            assert events[-1].time - penalty.time < RULES.penalty_time + 0.04
        elif back[0].detail == "half time":
            assert back[0].time in half_times
            assert back[0].time - penalty.time < RULES.penalty_time + 0.04
        else:
            assert RULES.penalty_time - 1e-6 <= back[0].time - penalty.time
            assert back[0].time - penalty.time <= RULES.penalty_time + 0.04


def test_event_times_never_go_back(match):
    times = [e.time for e in match[2]]
    assert times == sorted(times)
