"""The 2005 penalties: each removes the robot for 30 s, then it returns at the side line."""

import math

from harness import BLUE, RED, make_world, of_kind, run, sequence, stand, walk

from spqr.representations.game import GamePhase, Penalty
from spqr.representations.motion import Posture
from spqr.sim.params import BodyModel, SimParams
from spqr.sim.referee import Referee, Rules

RULES = Rules()


def playing(robots, ball=(0.0, 1000.0), params=None):
    world = make_world(robots, ball=ball, params=params)
    return world, Referee(world, RULES, phase=GamePhase.PLAYING)


def penalties(events):
    return [(e.team, e.player, e.detail) for e in of_kind(events, "penalty")]


# --- ball holding ------------------------------------------------------------------------

def test_keeping_the_ball_at_the_chin_for_three_seconds_is_ball_holding():
    world, referee = playing([(RED, 2, 0, 0, 0)], ball=(165, 0))
    assert penalties(run(world, referee, None, 2.9)) == []
    assert penalties(run(world, referee, None, 0.3)) == [(RED, 2, "ball_holding")]


def test_letting_the_ball_go_restarts_the_holding_clock():
    world, referee = playing([(RED, 2, 0, 0, 0)], ball=(165, 0))
    backs_off = sequence((2.0, stand()), (1.0, walk(vx=-150)), (1.0, walk(vx=150)))
    assert penalties(run(world, referee, {0: backs_off}, 5.5)) == []


def test_a_penalised_robot_is_off_the_field_and_its_penalty_is_published():
    world, referee = playing([(RED, 2, 0, 0, 0)], ball=(165, 0))
    run(world, referee, None, 3.5)
    player = referee.state.team(RED).player(2)
    assert player.penalty is Penalty.BALL_HOLDING
    assert 29.0 < player.secs_till_unpenalized < 30.0
    assert world.posture(0) is Posture.PENALIZED
    assert not world.field.on_carpet(world.pose(0).x, world.pose(0).y)


def test_after_30_seconds_the_robot_returns_at_the_side_line_of_its_own_half():
    world, referee = playing([(RED, 2, 0, 400, 0)], ball=(165, 400))
    removed = of_kind(run(world, referee, None, 3.5), "penalty")[0]
    back = of_kind(run(world, referee, None, 31.0), "return")
    assert len(back) == 1 and 30.0 <= back[0].time - removed.time <= 30.04  # one frame
    pose = world.pose(0)
    assert -600 < pose.x < 0  # own half (red defends -x), near the halfway line
    assert math.isclose(pose.y, -(1800 - 120.2))  # at the side line away from the ball
    assert math.isclose(pose.theta, math.pi / 2)  # facing into the field
    assert world.posture(0) is Posture.STANDING
    assert referee.state.team(RED).player(2).penalty is Penalty.NONE


def test_robots_returning_together_do_not_stand_on_each_other():
    world, referee = playing([(BLUE, 2, 0, 0, math.pi), (BLUE, 3, 0, 1500, math.pi / 2)],
                             ball=(-165, -20))
    run(world, referee, {1: walk(vx=300)}, 3.5)  # blue 2 holds, blue 3 leaves the field
    assert len(of_kind(referee.events, "penalty")) == 2
    run(world, referee, None, 31.0)
    a, b = world.pose(0), world.pose(1)
    assert a.x > 0 and b.x > 0 and math.dist((a.x, a.y), (b.x, b.y)) >= 2 * 120.2


# --- illegal defender --------------------------------------------------------------------

def test_the_third_robot_into_its_own_penalty_area_is_an_illegal_defender():
    world, referee = playing([(RED, 1, -2450, 0, 0), (RED, 2, -1900, 300, math.pi),
                              (RED, 3, -1700, -300, math.pi)])
    events = run(world, referee, {1: walk(vx=200), 2: walk(vx=200)}, 3.0)
    assert penalties(events) == [(RED, 3, "illegal_defender")]


def test_two_robots_in_the_penalty_area_are_legal():
    world, referee = playing([(RED, 1, -2450, 0, 0), (RED, 2, -1900, 300, math.pi),
                              (BLUE, 2, -1900, -300, math.pi)])
    events = run(world, referee, {1: walk(vx=200), 2: walk(vx=200)}, 3.0)
    assert penalties(events) == []


def test_the_goalkeeper_coming_in_last_is_never_the_illegal_defender():
    world, referee = playing([(RED, 1, -1700, 0, math.pi), (RED, 2, -2400, 400, 0),
                              (RED, 3, -2300, -400, 0)])
    events = run(world, referee, {0: walk(vx=200)}, 3.0)
    assert penalties(events) == [(RED, 3, "illegal_defender")]


# --- pushing -----------------------------------------------------------------------------

def test_pushing_the_goalkeeper_in_its_penalty_area_is_goalkeeper_pushing():
    world, referee = playing([(RED, 1, -2450, 0, 0), (BLUE, 2, -2150, 0, math.pi)])
    events = run(world, referee, {1: walk(vx=300)}, 1.5)
    assert penalties(events) == [(BLUE, 2, "goalkeeper_pushing")]


def test_pushing_the_goalkeeper_outside_its_area_is_not_goalkeeper_pushing():
    world, referee = playing([(RED, 1, -1200, 0, 0), (BLUE, 2, -900, 0, math.pi)])
    events = run(world, referee, {1: walk(vx=300)}, 1.5)
    assert penalties(events) == []


def test_pushing_an_opponent_for_three_seconds_is_player_pushing():
    world, referee = playing([(RED, 2, 0, 0, 0), (BLUE, 2, 300, 0, math.pi)])
    pusher = {1: walk(vx=300)}
    assert penalties(run(world, referee, pusher, 2.5)) == []
    assert penalties(run(world, referee, pusher, 1.5)) == [(BLUE, 2, "player_pushing")]


def test_short_pushes_with_breaks_are_not_player_pushing():
    world, referee = playing([(RED, 2, 0, 0, 0), (BLUE, 2, 300, 0, math.pi)])
    bursts = sequence((2.0, walk(vx=300)), (1.0, walk(vx=-200)), (2.5, walk(vx=300)))
    assert penalties(run(world, referee, {1: bursts}, 5.5)) == []


def test_pushing_a_teammate_is_not_judged():
    world, referee = playing([(RED, 2, 0, 0, 0), (RED, 3, -300, 0, 0)])
    assert penalties(run(world, referee, {1: walk(vx=300)}, 4.0)) == []


# --- leaving the field and fallen robots -------------------------------------------------

def test_walking_over_the_side_line_is_leaving_the_field():
    world, referee = playing([(RED, 4, 500, 1500, math.pi / 2)], ball=(0, 0))
    events = run(world, referee, {0: walk(vx=300)}, 3.0)
    assert penalties(events) == [(RED, 4, "leaving_the_field")]


def test_walking_into_the_goal_beyond_the_goal_line_is_leaving_the_field():
    world, referee = playing([(BLUE, 2, -2400, 0, math.pi)], ball=(0, 0))
    events = run(world, referee, {0: walk(vx=300)}, 3.0)
    assert penalties(events) == [(BLUE, 2, "leaving_the_field")]


def test_a_robot_that_cannot_get_up_is_removed_as_fallen():
    params = SimParams(body=BodyModel(getup_duration=20.0))
    world, referee = playing([(RED, 3, -800, 0, 0)], params=params)
    world.fall(0)
    assert penalties(run(world, referee, None, 4.8)) == []
    assert penalties(run(world, referee, None, 0.5)) == [(RED, 3, "fallen")]


def test_a_robot_that_gets_up_by_itself_is_not_penalised():
    world, referee = playing([(RED, 3, -800, 0, 0)])
    world.fall(0)
    assert penalties(run(world, referee, None, 8.0)) == []
    assert world.posture(0) is Posture.STANDING


def test_removal_and_return_are_a_kidnapping_that_odometry_does_not_see():
    world, referee = playing([(RED, 2, 0, 400, 0)], ball=(165, 400))
    before = world.odometry(0)
    run(world, referee, None, 34.0)
    assert of_kind(referee.events, "return")
    after = world.odometry(0)
    assert math.dist((before.x, before.y), (after.x, after.y)) < 1.0
    assert math.dist((world.pose(0).x, world.pose(0).y), (0, 400)) > 1000.0


def test_every_robot_obeying_one_controller_is_judged_alike():
    world, referee = playing([(RED, 3, 500, 1500, math.pi / 2), (BLUE, 3, -500, 1500, math.pi / 2)],
                             ball=(0, -1000))
    events = run(world, referee, walk(vx=300), 3.0)
    assert set(penalties(events)) == {(RED, 3, "leaving_the_field"), (BLUE, 3, "leaving_the_field")}
