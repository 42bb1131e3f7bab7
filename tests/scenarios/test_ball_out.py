"""Ball out: back in at the throw-in point on the side it left, in the half of the team that
kicked it out (towards that team's own goal)."""

import math

from harness import BLUE, RED, make_world, of_kind, run

from spqr.representations.game import GamePhase
from spqr.representations.motion import MotionRequest, MotionType
from spqr.sim.referee import Referee, Rules

KICK = MotionRequest(MotionType.KICK)


def kick_once(i, world, state):
    return KICK if world.tick < 40 else MotionRequest()


def ball_went_out(world, referee):
    return bool(of_kind(referee.events, "ball_out"))


def kick_out(team, x, y, theta):
    """One robot of `team` kicks a ball lying at its chin from (x, y) along theta."""
    world = make_world([(team, 2, x, y, theta)],
                       ball=(x + 165 * math.cos(theta), y + 165 * math.sin(theta)))
    referee = Referee(world, Rules(), phase=GamePhase.PLAYING)
    events = run(world, referee, {0: kick_once}, 5.0, until=ball_went_out)
    return world, referee, of_kind(events, "ball_out")


def test_kicked_over_the_side_line_by_red_comes_back_in_reds_half_on_that_side():
    world, referee, out = kick_out(RED, 1000, 1400, math.pi / 2)
    assert len(out) == 1 and out[0].team is RED
    assert world.ball_position == (-2300.0, 800.0)
    assert referee.state.drop_in_team is RED


def test_kicked_over_the_side_line_by_blue_comes_back_in_blues_half():
    world, _, out = kick_out(BLUE, -1000, -1400, -math.pi / 2)
    assert len(out) == 1 and out[0].team is BLUE
    assert world.ball_position == (2300.0, -800.0)


def test_shot_wide_over_the_opponent_goal_line_comes_back_in_the_shooters_half():
    world, _, out = kick_out(RED, 2300, 900, 0.0)
    assert len(out) == 1
    assert world.ball_position == (-2300.0, 800.0)


def test_kicked_over_its_own_goal_line_by_a_defender_comes_back_near_its_goal():
    world, _, out = kick_out(BLUE, 2300, -900, 0.0)  # blue defends +x
    assert len(out) == 1
    assert world.ball_position == (2300.0, -800.0)


def test_an_untouched_ball_rolling_out_comes_back_in_the_half_where_it_left():
    world = make_world([(RED, 2, 0, 0, 0)], ball=(-1500, 1500))
    world.place_ball(-1500, 1500, 0.0, 900.0)
    referee = Referee(world, Rules(), phase=GamePhase.PLAYING)
    out = of_kind(run(world, referee, None, 3.0, until=ball_went_out), "ball_out")
    assert len(out) == 1 and out[0].team is None
    assert world.ball_position == (-2300.0, 800.0)


def test_a_ball_on_the_line_is_still_in_play():
    edge = 1800 + 12.5 + 42 - 1  # the ball's far side still over the line's outer edge
    world = make_world([(RED, 2, 0, 0, 0)], ball=(500, edge))
    referee = Referee(world, Rules(), phase=GamePhase.PLAYING)
    assert of_kind(run(world, referee, None, 1.0), "ball_out") == []
    assert world.ball_position == (500, edge)


def test_the_time_since_the_throw_in_is_published():
    world, referee, _ = kick_out(RED, 1000, 1400, math.pi / 2)
    assert referee.state.secs_since_drop_in == 0.0
    run(world, referee, None, 2.0)
    assert math.isclose(referee.state.secs_since_drop_in, 2.0)
