"""Halves: the clock runs only in PLAYING, teams swap sides at half time, then FINISHED."""

import math

from harness import BLUE, RED, make_world, of_kind, phase_is, run, walk

from spqr.representations.game import GamePhase, Penalty
from spqr.sim.referee import Referee, Rules
from spqr.sim.world import TICK

SHORT = Rules(half_duration=4.0, initial_time=0.5, ready_time=1.0, set_time=0.5)
HALF = SHORT.initial_time + SHORT.ready_time + SHORT.set_time + SHORT.half_duration
TEAMS = [(RED, 1, 0, 0, 0), (RED, 2, 0, 0, 0), (BLUE, 1, 0, 0, 0), (BLUE, 2, 0, 0, 0)]


def half_time(world, referee):
    return bool(of_kind(referee.events, "half_time"))


def first_half():
    world = make_world(TEAMS)
    referee = Referee(world, SHORT)
    events = run(world, referee, None, HALF + 1.0, until=half_time)
    return world, referee, events


def test_red_defends_the_yellow_goal_at_minus_x_in_the_first_half():
    referee = Referee(make_world(TEAMS), SHORT)
    assert not referee.state.team(RED).defends_positive_x
    assert referee.state.team(BLUE).defends_positive_x
    assert referee.state.first_half and referee.state.kickoff_team is RED


def test_the_half_clock_stands_still_outside_playing():
    world = make_world(TEAMS)
    referee = Referee(world, SHORT)
    run(world, referee, None, 2.5, until=phase_is(GamePhase.PLAYING))
    assert referee.state.phase is GamePhase.PLAYING
    assert referee.state.secs_remaining == SHORT.half_duration
    run(world, referee, None, 1.0)
    assert math.isclose(referee.state.secs_remaining, SHORT.half_duration - 1.0)


def test_at_half_time_the_teams_swap_sides_and_the_other_team_kicks_off():
    world, referee, events = first_half()
    state = referee.state
    assert math.isclose(events[-2].time, HALF)  # half_time, then the new INITIAL
    assert state.phase is GamePhase.INITIAL and not state.first_half
    assert state.team(RED).defends_positive_x and not state.team(BLUE).defends_positive_x
    assert state.kickoff_team is BLUE
    assert state.secs_remaining == SHORT.half_duration


def test_after_half_time_each_team_stands_in_its_new_own_half():
    world, _, _ = first_half()
    for i, slot in enumerate(world.slots):
        assert (world.pose(i).x > 0) == (slot.team is RED)


def test_the_game_finishes_after_the_second_half():
    world, referee, _ = first_half()
    events = run(world, referee, None, HALF + 1.0)
    assert referee.finished and referee.state.phase is GamePhase.FINISHED
    assert math.isclose(events[-1].time, 2 * HALF)
    assert [e.detail for e in of_kind(events, "phase")] == ["ready", "set", "playing", "finished"]


def test_penalties_end_at_half_time():
    world = make_world(TEAMS)
    referee = Referee(world, SHORT)
    run(world, referee, None, 2.5, until=phase_is(GamePhase.PLAYING))
    run(world, referee, {1: walk(vx=-300)}, 3.0)  # red 2 faces -y: walks over the side line
    assert referee.state.team(RED).player(2).penalty is Penalty.LEAVING_THE_FIELD
    events = run(world, referee, None, 3.0, until=half_time)
    assert [(e.team, e.player, e.detail) for e in of_kind(events, "return")] == [
        (RED, 2, "half time")]
    assert referee.state.team(RED).player(2).penalty is Penalty.NONE
    assert world.pose(1).x > 0 and abs(world.pose(1).y) < 1800


def test_a_goal_in_the_last_frame_of_the_half_counts_and_the_half_ends():
    world = make_world([(RED, 2, 1500, 1000, 0), (BLUE, 2, -1500, -1000, math.pi)])
    referee = Referee(world, Rules(half_duration=1.0, halves=1), phase=GamePhase.PLAYING)
    run(world, referee, None, 29 / 30)  # 120 of the half's 125 ticks
    world.place_ball(2670, 0, 2000, 0)  # wholly in the goal on the 5th tick
    events = world.step(5)
    assert events.goal == 1 and events.ticks == 5
    referee.update(events, events.ticks * TICK)
    assert referee.finished and referee.state.team(RED).score == 1
    assert [e.kind.value for e in referee.events[-2:]] == ["goal", "phase"]
