"""Goals: the score goes to the attacking team, then READY for the other team's kick-off."""

import math

from harness import BLUE, RED, make_world, of_kind, phase_is, run, scored, striker, when_playing

from spqr.representations.game import GamePhase
from spqr.sim.placement import legal_for_kickoff
from spqr.sim.referee import Referee, Rules

TEAMS = [(RED, 1, -2450, 0, 0), (RED, 2, -1000, 0, 0), (BLUE, 1, 2450, 600, math.pi),
         (BLUE, 2, 1000, -800, math.pi)]


def roll_into(goal_x):
    """The ball rolling from 600 mm in front of the goal at x = goal_x into it."""
    world = make_world(TEAMS)
    side = math.copysign(1, goal_x)
    world.place_ball(goal_x - side * 600, 100, side * 1500, 0.0)
    referee = Referee(world, Rules(), phase=GamePhase.PLAYING)
    events = run(world, referee, None, 3.0, until=phase_is(GamePhase.READY))
    return world, referee, events


def test_a_ball_in_the_skyblue_goal_scores_for_red_in_the_first_half():
    _, referee, events = roll_into(2700)
    assert [(t.color, t.score) for t in referee.state.teams] == [(RED, 1), (BLUE, 0)]
    assert [e.team for e in of_kind(events, "goal")] == [RED]


def test_a_ball_in_the_yellow_goal_scores_for_blue():
    _, referee, _ = roll_into(-2700)
    assert referee.state.team(BLUE).score == 1 and referee.state.team(RED).score == 0


def test_after_a_goal_the_other_team_kicks_off_from_the_centre_spot():
    world, referee, _ = roll_into(2700)
    assert referee.state.phase is GamePhase.READY
    assert referee.state.kickoff_team is BLUE
    assert world.ball_position == (0.0, 0.0)


def test_the_kick_off_after_a_goal_is_played_with_the_conceding_team_kicking():
    world, referee, _ = roll_into(2700)
    run(world, referee, None, Rules().ready_time + 0.5, until=phase_is(GamePhase.SET))
    for i, slot in enumerate(world.slots):
        assert legal_for_kickoff(world, i, referee.attack_sign(i), slot.team is BLUE)


def kick_off_goal_time(seed):
    """Seconds from the kick-off whistle to a lone red striker's goal past a still keeper."""
    world = make_world([(RED, 2, -250, 0, 0), (BLUE, 1, 2450, 0, math.pi)], seed=seed)
    referee = Referee(world, Rules(set_time=1.0), phase=GamePhase.SET)
    shooter = when_playing(striker((2700.0, 250.0)))  # beside the keeper
    goals = of_kind(run(world, referee, {0: shooter}, 26.0, until=scored), "goal")
    assert all(g.team is RED for g in goals)
    return goals[0].time - 1.0 if goals else math.inf


def test_a_striker_scores_within_25_seconds_of_most_kick_offs():
    times = [kick_off_goal_time(seed) for seed in range(10)]
    assert sum(t <= 25.0 for t in times) >= 6, times  # most of them


def test_a_goal_within_ten_seconds_of_a_throw_in_near_the_opponent_goal():
    scored_in = []
    for seed in range(3):
        world = make_world([(RED, 3, 1800, 1000, -0.5)], ball=(2300, 800), seed=seed)
        referee = Referee(world, Rules(), phase=GamePhase.PLAYING)
        goals = of_kind(run(world, referee, {0: striker((2700.0, 0.0))}, 10.0, until=scored),
                        "goal")
        scored_in.append(bool(goals) and goals[0].team is RED)
    assert sum(scored_in) >= 2
