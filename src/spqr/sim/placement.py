"""Where the referee puts robots and the ball: kick-off, throw-in, penalty return, bench.

Positions are given in the team frame (+x towards the opponent goal) and turned into the
global frame with the team's attack sign (+1 when it attacks the goal at +x).
The footprint is the world's capsule (axis half-length + radius along the heading).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.field import Field
from spqr.sim import state as S
from spqr.sim.rules import Rules
from spqr.sim.world import World

# Manual kick-off placement (team frame, by player number), as human referees place robots
# that did not reach a legal position in READY: keeper in its penalty area, the kicker just
# behind the ball, the others back in the own half (the defending side outside the circle).
KICKOFF_SPOTS = {
    True: {1: (-2450.0, 0.0), 2: (-250.0, 0.0), 3: (-800.0, 800.0), 4: (-800.0, -800.0)},
    False: {1: (-2450.0, 0.0), 2: (-900.0, 0.0), 3: (-1300.0, 700.0), 4: (-1300.0, -700.0)},
}
INITIAL_SPACING = 500.0  # robots along the side line before a half, by number (mm)
BENCH_MARGIN = 400.0  # penalised robots wait this far outside the carpet (mm)


def body_extent(theta: float, world: World) -> tuple[float, float]:
    """Half-extents (x, y) of a robot's capsule with heading theta, in the global axes."""
    b = world.params.body
    return (b.half_length * abs(math.cos(theta)) + b.radius,
            b.half_length * abs(math.sin(theta)) + b.radius)


def in_field(world: World, i: int) -> bool:
    """The whole body inside the side and goal lines."""
    x, y, th = world.robots[i, S.X], world.robots[i, S.Y], world.robots[i, S.TH]
    ex, ey = body_extent(th, world)
    return abs(x) + ex <= world.field.half_length and abs(y) + ey <= world.field.half_width


def kickoff_legality(world: World, attack_sign: np.ndarray, kicking: np.ndarray) -> np.ndarray:
    """Per robot: the whole body inside the field and in the own half, and for the defending
    team clear of the centre circle (capsule axis at least radius + circle radius from it)."""
    b, f = world.params.body, world.field
    legal = np.zeros(len(world), np.bool_)
    _kickoff_legality(world.robots, attack_sign, kicking, b.half_length, b.radius,
                      f.half_length, f.half_width, f.center_circle_radius, legal)
    return legal


@njit(cache=True)
def _kickoff_legality(robots: np.ndarray, attack_sign: np.ndarray, kicking: np.ndarray,
                      half: float, radius: float, field_x: float, field_y: float,
                      circle: float, legal: np.ndarray) -> None:
    for i in range(robots.shape[0]):
        x, y = robots[i, S.X], robots[i, S.Y]
        c, s = math.cos(robots[i, S.TH]), math.sin(robots[i, S.TH])
        ex, ey = half * abs(c) + radius, half * abs(s) + radius
        inside = abs(x) + ex <= field_x and abs(y) + ey <= field_y
        own_half = attack_sign[i] * x + ex <= 0.0
        t = min(1.0, max(-1.0, -(x * c + y * s) / half))  # the centre spot onto the axis
        clear = math.hypot(x + t * half * c, y + t * half * s) >= radius + circle
        legal[i] = inside and own_half and (kicking[i] or clear)


def legal_for_kickoff(world: World, i: int, attack_sign: int, kicking: bool) -> bool:
    """Robot i alone: see `kickoff_legality`."""
    n = len(world)
    legal = kickoff_legality(world, np.full(n, float(attack_sign)), np.full(n, kicking))
    return bool(legal[i])


def to_global(spot: tuple[float, float], attack_sign: int) -> tuple[float, float]:
    return attack_sign * spot[0], attack_sign * spot[1]


def facing(attack_sign: int) -> float:
    """Heading towards the opponent goal."""
    return 0.0 if attack_sign > 0 else math.pi


def is_free(world: World, x: float, y: float, others: list[int], rules: Rules) -> bool:
    """No robot of `others` within two bounding circles (plus clearance) of (x, y)."""
    if not others:
        return True
    b = world.params.body
    reach = 2.0 * (b.half_length + b.radius) + rules.placement_clearance
    xy = world.robots[others][:, [S.X, S.Y]]
    return bool(np.all(np.hypot(xy[:, 0] - x, xy[:, 1] - y) >= reach))


def free_spot(world: World, x: float, y: float, step_x: float, others: list[int],
              rules: Rules) -> tuple[float, float]:
    """(x, y), or the first free spot stepping by step_x (towards the own goal) from it."""
    half = world.field.half_length - world.params.body.half_length - world.params.body.radius
    for k in range(12):
        cx = x + k * step_x
        if abs(cx) > half:
            break
        if is_free(world, cx, y, others, rules):
            return cx, y
    for k in range(1, 12):  # a crowded own half: try sideways
        for side in (1.0, -1.0):
            cy = y + side * k * rules.return_spacing
            if abs(cy) < world.field.half_width and is_free(world, x, cy, others, rules):
                return x, cy
    return x, y


def kickoff_spot(world: World, i: int, attack_sign: int, kicking: bool, others: list[int],
                 rules: Rules) -> tuple[float, float, float]:
    """A legal kick-off pose for robot i, clear of the robots in `others`."""
    spot = to_global(KICKOFF_SPOTS[kicking][min(world.slots[i].number, 4)], attack_sign)
    x, y = free_spot(world, spot[0], spot[1], -attack_sign * rules.return_spacing, others, rules)
    return x, y, facing(attack_sign)


def initial_spot(world: World, i: int, attack_sign: int) -> tuple[float, float, float]:
    """Before a half: on the +y side line of the own half, facing into the field."""
    number = world.slots[i].number
    _, ey = body_extent(-math.pi / 2, world)
    x = -attack_sign * INITIAL_SPACING * number
    return x, world.field.half_width - ey, -math.pi / 2


def return_spot(world: World, i: int, attack_sign: int, rules: Rules,
                others: list[int]) -> tuple[float, float, float]:
    """Penalty return: body just inside the side line away from the ball, in the own half
    `return_from_halfway` from the halfway line, facing into the field (next spot further
    back when taken)."""
    ball_y = float(world.ball[S.BY])
    side = -1.0 if ball_y > 0.0 else 1.0
    _, ey = body_extent(math.pi / 2, world)
    x0 = -attack_sign * rules.return_from_halfway
    x, y = free_spot(world, x0, side * (world.field.half_width - ey),
                     -attack_sign * rules.return_spacing, others, rules)
    return x, y, -side * math.pi / 2


def bench_spot(world: World, i: int) -> tuple[float, float, float]:
    """Off the carpet beside the +y side, one spot per robot, so a penalised robot is nowhere
    near play (the physics also ignores it)."""
    n = len(world)
    x = (i - (n - 1) / 2) * 2.0 * (world.params.body.half_length + world.params.body.radius)
    return x, world.field.carpet_width / 2 + BENCH_MARGIN, -math.pi / 2


def throw_in_point(field: Field, ball_x: float, ball_y: float,
                   kicker_attack_sign: int | None) -> tuple[float, float]:
    """The throw-in point on the side (+y/-y) where the ball went out, in the half of the
    team that kicked it out (towards its own goal); the ball's own half if nobody touched it."""
    if kicker_attack_sign is None:
        half = 1.0 if ball_x >= 0.0 else -1.0
    else:
        half = -float(kicker_attack_sign)
    side = 1.0 if ball_y >= 0.0 else -1.0
    return next(p for p in field.throw_in_points if p[0] * half > 0 and p[1] * side > 0)


def ball_out(field: Field, ball_x: float, ball_y: float) -> bool:
    """The whole ball beyond the outer edge of a side line, or of a goal line beside the goal."""
    edge = field.line_width / 2 + field.ball_radius
    if abs(ball_y) > field.half_width + edge:
        return True
    return abs(ball_x) > field.half_length + edge and abs(ball_y) >= field.goal_width / 2
