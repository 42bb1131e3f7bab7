"""Kick-off: READY gives the robots time to walk, SET fixes illegal positions, ball on the spot."""

import math

from harness import BLUE, RED, go_to, make_world, of_kind, phase_is, run, walk

from spqr.representations.game import GamePhase
from spqr.sim.placement import legal_for_kickoff
from spqr.sim.referee import Referee, Rules

RULES = Rules(ready_time=2.0, set_time=1.0)
# red kicks off and defends -x; blue defends +x
LEGAL = [(RED, 1, -2450, 0, 0), (RED, 2, -300, 0, 0), (BLUE, 1, 2450, 0, math.pi),
         (BLUE, 2, 900, 0, math.pi)]
ILLEGAL = [(RED, 3, 1000, 500, 0),  # in the opponent half
           (RED, 4, -40, -600, 0),  # straddling the halfway line
           (BLUE, 3, 150, 100, math.pi),  # defender inside the centre circle
           (BLUE, 4, -700, -900, math.pi)]  # in the kicking team's half


def legal(world, referee, i):
    kicking = world.slots[i].team is referee.state.kickoff_team
    return legal_for_kickoff(world, i, referee.attack_sign(i), kicking)


def test_set_places_every_illegal_robot_at_a_legal_position():
    world = make_world(LEGAL + ILLEGAL, ball=(500, 300))
    referee = Referee(world, RULES, phase=GamePhase.READY)
    assert not any(legal(world, referee, i) for i in range(4, 8))
    events = run(world, referee, None, 5.0, until=phase_is(GamePhase.SET))
    assert referee.state.phase is GamePhase.SET
    assert all(legal(world, referee, i) for i in range(8))
    assert sorted((e.team, e.player) for e in of_kind(events, "placement")) == sorted(
        (team, number) for team, number, *_ in ILLEGAL)


def test_set_leaves_legally_placed_robots_where_they_stand():
    world = make_world(LEGAL + ILLEGAL)
    referee = Referee(world, RULES, phase=GamePhase.READY)
    run(world, referee, None, 5.0, until=phase_is(GamePhase.SET))
    for i, (_, _, x, y, _) in enumerate(LEGAL):
        assert world.pose(i).x == x and world.pose(i).y == y


def test_placed_robots_do_not_overlap():
    crowd = [(RED, n, 300 + 10 * n, 50 * n, 0) for n in (1, 2, 3, 4)]
    world = make_world(crowd + [(BLUE, n, -300 - 10 * n, 50 * n, math.pi) for n in (1, 2, 3, 4)])
    referee = Referee(world, RULES, phase=GamePhase.READY)
    run(world, referee, None, 5.0, until=phase_is(GamePhase.SET))
    xy = [(world.pose(i).x, world.pose(i).y) for i in range(8)]
    gaps = [math.dist(a, b) for k, a in enumerate(xy) for b in xy[k + 1:]]
    assert min(gaps) >= 2 * (53.0 + 67.2)
    assert all(legal(world, referee, i) for i in range(8))


def test_robots_walking_to_their_positions_in_ready_need_no_placement():
    start = [(RED, 2, -1500, 1200, 0), (BLUE, 2, 1500, -1200, math.pi)]
    world = make_world(start)
    referee = Referee(world, Rules(ready_time=10.0, set_time=1.0), phase=GamePhase.READY)
    targets = {0: go_to(-400, 0, 0), 1: go_to(700, 0, math.pi)}
    events = run(world, referee, targets, 12.0, until=phase_is(GamePhase.SET))
    assert referee.state.phase is GamePhase.SET
    assert of_kind(events, "placement") == []


def test_set_puts_the_ball_on_the_centre_spot_and_playing_follows():
    world = make_world(LEGAL, ball=(1200, -700))
    referee = Referee(world, RULES, phase=GamePhase.READY)
    events = run(world, referee, None, 3.5, until=phase_is(GamePhase.PLAYING))
    assert world.ball_position == (0.0, 0.0)
    phases = [(e.time, e.detail) for e in of_kind(events, "phase")]
    assert phases == [(2.0, "set"), (3.0, "playing")]


def test_initial_carries_each_team_to_the_side_line_of_its_own_half():
    world = make_world([(RED, n, 0, 0, 0) for n in (1, 2, 3, 4)]
                       + [(BLUE, n, 0, 0, 0) for n in (1, 2, 3, 4)])
    Referee(world, Rules())
    for i, slot in enumerate(world.slots):
        pose = world.pose(i)
        assert (pose.x < 0) == (slot.team is RED)
        assert 1600 < pose.y < 1800 and math.isclose(pose.theta, -math.pi / 2)


def test_ready_ends_early_once_every_robot_stands_in_a_legal_position():
    world = make_world(LEGAL)
    referee = Referee(world, Rules(ready_time=30.0), phase=GamePhase.READY)
    events = run(world, referee, None, 30.0, until=phase_is(GamePhase.SET))
    assert [(e.time, e.detail) for e in of_kind(events, "phase")] == [(2.0, "set")]


def test_ready_runs_its_full_time_while_a_robot_is_still_walking():
    world = make_world(LEGAL)
    referee = Referee(world, Rules(ready_time=10.0), phase=GamePhase.READY)
    circling = {3: walk(vx=100.0, omega=0.8)}
    events = run(world, referee, circling, 12.0, until=phase_is(GamePhase.SET))
    assert [(e.time, e.detail) for e in of_kind(events, "phase")] == [(10.0, "set")]
