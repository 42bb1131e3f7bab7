"""A short scripted 4 v 4 match: what a coach checks in the log after a full game."""

import math
import re

import pytest
from harness import BLUE, RED, go_to, make_world, of_kind, run, striker

from spqr.representations.game import GamePhase, Penalty, RefereeEventKind
from spqr.representations.motion import MotionRequest, Posture
from spqr.sim import state as S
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


def play(seed: int):
    """The scripted match of `seed`, watched each frame: the legality and penalty checks, and
    the world as the referee left it at each kick-off, throw-in and return from a penalty."""
    world = make_world([(team, n, 0, 0, 0) for team in (RED, BLUE) for n in (1, 2, 3, 4)], seed=seed)
    referee = Referee(world, RULES)
    checks = {"set_illegal": 0, "mismatch": 0}
    seen = {"kickoffs": [], "throw_ins": [], "returns": []}
    index = {(slot.team, slot.number): i for i, slot in enumerate(world.slots)}

    def watch(world, referee):
        state = referee.state
        for i, slot in enumerate(world.slots):
            out = state.team(slot.team).player(slot.number).penalty is not Penalty.NONE
            checks["mismatch"] += out != (world.posture(i) is Posture.PENALIZED)
            if state.phase is GamePhase.SET and not out:
                kicking = slot.team is state.kickoff_team
                checks["set_illegal"] += not legal_for_kickoff(world, i, referee.attack_sign(i),
                                                               kicking)
        for e in referee.events[watch.read:]:
            i = index.get((e.team, e.player))
            if e.kind is RefereeEventKind.PHASE and e.detail == "playing":
                seen["kickoffs"].append((e.time, state.kickoff_team, tuple(world.ball_position)))
            elif e.kind is RefereeEventKind.BALL_OUT:
                seen["throw_ins"].append((e, None if i is None else referee.attack_sign(i),
                                          tuple(world.ball_position)))
            elif e.kind is RefereeEventKind.RETURN and e.detail != "half time":
                seen["returns"].append((e, referee.attack_sign(i), world.robots[i, [S.X, S.Y, S.TH]],
                                        world.ball_position[1]))
        watch.read = len(referee.events)
        return False

    watch.read = 0
    events = run(world, referee, scripted_team, 200.0, until=watch)
    return world, referee, events, checks, seen


@pytest.fixture(scope="module")
def match():
    return play(11)


def test_the_match_runs_to_the_end(match):
    _, referee, events, _, _ = match
    assert referee.finished
    assert len(of_kind(events, "half_time")) == 1


def test_the_score_is_the_count_of_goals(match):
    _, referee, events, _, _ = match
    goals = of_kind(events, "goal")
    for team in referee.state.teams:
        assert team.score == sum(g.team is team.color for g in goals)


def test_every_robot_in_set_stands_legally(match):
    assert match[3]["set_illegal"] == 0


def test_the_published_penalties_match_the_robots_taken_off(match):
    assert match[3]["mismatch"] == 0


def test_every_penalised_robot_returns_after_its_time_or_at_half_time(match):
    _, referee, events, _, _ = match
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


def test_the_scripted_teams_score_kick_the_ball_out_and_are_penalised(match):
    # seeds 11 / 12 / 13 measured 2 / 1 / 0 goals, 5 / 8 / 5 balls out, 8 / 9 / 6 penalties
    # (pushing, illegal defender, fallen, since 3a0bc7a robots fall); bounds about half of
    # seed 11's: a referee that stops judging, or robots that stop playing, break them
    _, _, events, _, _ = match
    assert len(of_kind(events, "goal")) >= 1
    assert len(of_kind(events, "ball_out")) >= 2
    assert len(of_kind(events, "penalty")) >= 4


def test_after_a_goal_the_conceding_team_kicks_off_from_the_centre(match):
    _, _, events, _, seen = match
    kickoffs, goals = seen["kickoffs"], of_kind(events, "goal")
    second_half = of_kind(events, "half_time")[0].time
    assert len(kickoffs) == 2 + len(goals)  # the two halves' and one after each goal
    assert kickoffs[0][1] is RED
    assert next(k for k in kickoffs if k[0] > second_half)[1] is BLUE
    for goal in goals:
        time, team, ball = next(k for k in kickoffs if k[0] > goal.time)
        assert team is not goal.team and math.hypot(*ball) < 1.0


def test_a_ball_out_comes_back_at_the_throw_in_point_of_its_side_towards_the_kickers_goal(match):
    world, _, _, _, seen = match
    points = {(round(x), round(y)) for x, y in world.field.throw_in_points}
    assert seen["throw_ins"]
    for event, kicker_sign, ball in seen["throw_ins"]:
        out_x, out_y = map(float, re.match(r"out at \((-?\d+), (-?\d+)\)", event.detail).groups())
        x, y = round(ball[0]), round(ball[1])
        assert (x, y) in points and y * out_y > 0
        assert x * (-kicker_sign if kicker_sign is not None else out_x) > 0


def test_a_robot_back_from_a_penalty_stands_in_its_own_half_at_the_side_away_from_the_ball(match):
    world, _, _, _, seen = match
    assert len(seen["returns"]) >= 3  # seed 11 measured 5 (and 3 at half time)
    for _, attack_sign, (x, y, theta), ball_y in seen["returns"]:
        assert x * attack_sign <= -RULES.return_from_halfway + 1e-6  # own half
        assert world.field.half_width - 200.0 < abs(y) < world.field.half_width
        assert (y < 0) == (ball_y > 0)  # away from the ball
        assert math.isclose(theta, -math.copysign(math.pi / 2, y))  # facing into the field
