"""Utility functions: how well this robot can play each role now, in [0, 1].

Every utility is a continuous closeness 1 / (1 + cost / scale) with a cost in mm, so utilities of two
robots compare like the times they need to take up the role; it is multiplied by the
localization confidence (a robot that does not know where it is should not take a role that
depends on position). A robot that cannot play (penalized, fallen, pose invalid) has utility 0
for every role, which removes it from the assignment. Utilities are quantized to integers
(`UTILITY_SCALE`) before anything else uses them: the wire carries exactly these integers, so
every robot runs the assignment on identical numbers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from spqr.coordination.roles import ROLES
from spqr.field import FIELD, normalize_angle
from spqr.representations.coordination import Role

UTILITY_SCALE = 10_000  # quantum 1e-4; fits the wire's uint16
OWN_GOAL = (-FIELD.half_length, 0.0)
OPPONENT_GOAL = (FIELD.half_length, 0.0)


@dataclass(frozen=True, slots=True)
class UtilityParams:
    """Costs in mm (turning in mm per rad), times in s. Defaults reason as the docstrings say."""

    turn_cost: float = 250.0          # the ERS-7 turns ~2 rad/s and walks ~400 mm/s: 1 rad ~ 200 mm
    turn_near: float = 200.0          # mm: closer than this to the ball, turning counts less
    wrong_side_cost: float = 600.0    # a striker in front of the ball must walk around it
    side_ramp: float = 300.0          # mm over which that cost grows, so that noise cannot flip it
    striker_scale: float = 1000.0
    defender_scale: float = 1000.0
    supporter_scale: float = 1000.0
    keeper_scale: float = 1500.0
    defender_gap: float = 1200.0      # defender stays this far behind the ball (as the baseline)
    supporter_gap: float = 800.0      # supporter: this far behind, on the other side
    supporter_side: float = 700.0
    ball_memory: float = 4.0          # s: past it the ball is unknown, the striker has no target
    deviation_scale: float = 500.0    # mm of pose spread that halves the confidence


class Situation(NamedTuple):
    """What a robot knows of itself and the ball, team frame (mm, rad, s), and its body state.
    The coordinator replaces the ball by the team's freshest before computing utilities
    (a named tuple: built twice per robot and frame)."""

    x: float
    y: float
    theta: float
    deviation: float
    ball_x: float
    ball_y: float
    ball_vx: float = 0.0
    ball_vy: float = 0.0
    ball_age: float = 0.0
    pose_valid: bool = True
    penalized: bool = False
    fallen: bool = False
    ball_deviation: float = 0.0  # mm, 1 sigma of the own ball; 0: not estimated

    @property
    def able(self) -> bool:
        """Whether the robot can play a role at all."""
        return self.pose_valid and not self.penalized and not self.fallen

    def with_ball(self, x: float, y: float, age: float) -> Situation:
        """The same robot with another ball (the team's), built directly (`_replace` looks
        every field up by name)."""
        return Situation(self.x, self.y, self.theta, self.deviation, x, y, self.ball_vx,
                         self.ball_vy, age, self.pose_valid, self.penalized, self.fallen,
                         self.ball_deviation)


def confidence(s: Situation, p: UtilityParams) -> float:
    return 1.0 / (1.0 + s.deviation / p.deviation_scale)


def closeness(cost: float, scale: float) -> float:
    return 1.0 / (1.0 + max(cost, 0.0) / scale)


def striker(s: Situation, p: UtilityParams) -> float:
    """Time to reach the ball ready to kick: distance, turning towards it, and going round
    the ball when standing between it and the opponent goal. No known ball: no striker utility
    beyond what distance to the centre (the likely ball place) gives."""
    if s.ball_age > p.ball_memory:
        return 0.1 * closeness(math.hypot(s.x, s.y), p.striker_scale)
    dx, dy = s.ball_x - s.x, s.ball_y - s.y
    turn = abs(normalize_angle(math.atan2(dy, dx) - s.theta))
    goal_dir = math.atan2(OPPONENT_GOAL[1] - s.ball_y, OPPONENT_GOAL[0] - s.ball_x)
    ahead = -(dx * math.cos(goal_dir) + dy * math.sin(goal_dir))  # > 0: robot past the ball
    distance = math.hypot(dx, dy)
    turning = p.turn_cost * turn * distance / (distance + p.turn_near)  # at the ball, no bearing
    cost = distance + turning + p.wrong_side_cost * ramp(ahead, p.side_ramp)
    return closeness(cost, p.striker_scale)


def ramp(v: float, width: float) -> float:
    """0 below -width/2, 1 above +width/2, linear between: a step made continuous."""
    return min(1.0, max(0.0, v / width + 0.5))


def defender_home(s: Situation, p: UtilityParams) -> tuple[float, float]:
    """Between the ball and the own goal, out of the penalty area (as the baseline's home)."""
    return max(-1700.0, min(-400.0, s.ball_x - p.defender_gap)), 0.4 * s.ball_y


def supporter_home(s: Situation, p: UtilityParams) -> tuple[float, float]:
    """Behind the ball on the far side, ready for a rebound or a pass."""
    return max(-600.0, s.ball_x - p.supporter_gap), -p.supporter_side if s.ball_y > 0 else p.supporter_side


def defender(s: Situation, p: UtilityParams) -> float:
    """Distance to the defending spot; a robot already goal-side of the ball is preferred
    because it need not run back past the ball."""
    hx, hy = defender_home(s, p)
    behind = p.wrong_side_cost * ramp(s.x - s.ball_x, p.side_ramp)
    return closeness(math.hypot(hx - s.x, hy - s.y) + behind, p.defender_scale)


def supporter(s: Situation, p: UtilityParams) -> float:
    hx, hy = supporter_home(s, p)
    return closeness(math.hypot(hx - s.x, hy - s.y), p.supporter_scale)


def goalkeeper(s: Situation, p: UtilityParams) -> float:
    """Closeness to the own goal: only matters when the goalkeeper role is dynamic."""
    return closeness(math.hypot(OWN_GOAL[0] - s.x, OWN_GOAL[1] - s.y), p.keeper_scale)


UTILITY = {Role.GOALKEEPER: goalkeeper, Role.STRIKER: striker, Role.DEFENDER: defender,
           Role.SUPPORTER: supporter}
assert tuple(UTILITY) == ROLES  # `utilities` calls them in this wire order


def utilities(s: Situation, p: UtilityParams) -> tuple[float, ...]:
    """Utilities in [0, 1] in wire order (`ROLES`); all 0 for a robot that cannot play."""
    if not s.able:
        return (0.0,) * len(ROLES)
    conf = confidence(s, p)
    return (goalkeeper(s, p) * conf, striker(s, p) * conf, defender(s, p) * conf,
            supporter(s, p) * conf)


def quantize(values: tuple[float, ...], able: bool) -> tuple[int, ...]:
    """Wire integers; an able robot bids at least 1 for every role, an unable one 0."""
    if not able:
        return (0,) * len(values)
    return tuple([1 if q < 1 else UTILITY_SCALE if q > UTILITY_SCALE else q
                  for q in [round(v * UTILITY_SCALE) for v in values]])
