"""Utilities: what makes a robot good at a role, and what removes it from the assignment."""

import math

from spqr.coordination.roles import ROLES
from spqr.coordination.utility import UTILITY, Situation, UtilityParams, quantize, utilities
from spqr.representations.coordination import Role

P = UtilityParams()


def at(x, y, theta=0.0, ball=(0.0, 0.0), age=0.0, deviation=0.0, able=True):
    return Situation(x, y, theta, deviation, ball[0], ball[1], ball_age=age, penalized=not able)


def u(role, s):
    return UTILITY[role](s, P)


def test_the_robot_behind_the_ball_facing_it_is_the_better_striker():
    behind, ahead = at(-400, 0), at(400, 0, theta=math.pi)
    facing_away = at(-400, 0, theta=math.pi)
    assert u(Role.STRIKER, behind) > u(Role.STRIKER, ahead)
    assert u(Role.STRIKER, behind) > u(Role.STRIKER, facing_away)


def test_the_striker_utility_is_continuous_for_a_robot_walking_past_the_ball():
    values = [u(Role.STRIKER, at(x, 100, ball=(0, 0))) for x in range(-400, 401, 10)]
    assert max(abs(a - b) for a, b in zip(values, values[1:], strict=False)) < 0.02


def test_the_defender_is_the_robot_near_the_spot_between_ball_and_own_goal():
    assert u(Role.DEFENDER, at(-1300, 0, ball=(0, 0))) > u(Role.DEFENDER, at(500, 0, ball=(0, 0)))


def test_the_supporter_stands_behind_the_ball_on_the_far_side():
    ball = (800, 600)
    assert u(Role.SUPPORTER, at(0, -700, ball=ball)) > u(Role.SUPPORTER, at(0, 700, ball=ball))


def test_the_keeper_utility_is_highest_at_the_own_goal():
    assert u(Role.GOALKEEPER, at(-2500, 0)) > u(Role.GOALKEEPER, at(0, 0))


def test_an_old_ball_leaves_little_striker_utility():
    assert u(Role.STRIKER, at(-300, 0, age=10.0)) < 0.1 < u(Role.STRIKER, at(-300, 0, age=0.5))


def test_a_poorly_localized_robot_bids_less_for_every_role():
    sure, lost = utilities(at(-300, 0), P), utilities(at(-300, 0, deviation=1000.0), P)
    assert all(a > b for a, b in zip(sure, lost, strict=True))


def test_a_robot_that_cannot_play_bids_zero_and_one_that_can_at_least_one_quantum():
    assert quantize(utilities(at(0, 0, able=False), P), False) == (0,) * len(ROLES)
    far = at(2700, 1800, ball=(-2700, -1800), deviation=60000.0)
    assert min(quantize(utilities(far, P), True)) >= 1
