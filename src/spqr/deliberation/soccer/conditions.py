"""The conditions the soccer plans sense, as functions of the robot's `SoccerWorld`.

They are the external conditions of the plans (`ball_known`, `kickable`, ...): the executor
samples each at most once per tick and logs its value, so the plan debugger shows why every
transition fired.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from spqr.deliberation.pnp import Registry
from spqr.deliberation.soccer.world import SoccerWorld, by_own_goal_line, near_own_line
from spqr.representations.coordination import Role
from spqr.skills.positions import OWN_GOAL

DANGER_DISTANCE = 900.0  # mm from the own goal centre where the keeper goes out to clear
PASS_ZONE_X = 1000.0     # mm: the striker passes from behind this line (not near the goal)
PASS_EVERY = 15.0        # s: ... at most once in this long


def ball_known(w: SoccerWorld) -> bool:
    return w.ball.known


def kickable(w: SoccerWorld) -> bool:
    """A fresh ball in the kick window, lined up with the kicking line and the aim."""
    lx, ly, heading_error = w.kick_offset()
    return w.ball.age < w.params.kick_memory and w.kick_line().ready(lx, ly, heading_error, w.params)


def ball_in_zone(w: SoccerWorld) -> bool:
    """The striker chases everywhere, the defender in its own half, the supporter in the
    opponent half (the baseline's split of the field), each unless a teammate seen nearer
    the ball plays it: then it holds its position (one chaser)."""
    if w.role is Role.DEFENDER:
        return w.ball.known and w.ball.x < 0.0 and not w.teammate_at_ball()
    if w.role is Role.SUPPORTER:
        return w.ball.known and w.ball.x > 0.0 and not w.teammate_at_ball()
    return w.ball.known


def shot_coming(w: SoccerWorld) -> bool:
    """A fast ball towards the own goal, close and in front of the keeper."""
    p = w.params
    lx, ly = w.ball_local()
    return (w.ball.known and w.ball.vx < -p.block_speed and lx > 0.0
            and math.hypot(lx, ly) < p.block_distance)


def ball_dangerous(w: SoccerWorld) -> bool:
    """A ball near the own goal and in front of the keeper, or by or near its goal line
    (behind it: beside the mouth no field player gets behind it, before it they make way,
    `SoccerWorld.keeper_clears`): go out and clear it."""
    p = w.params
    return (w.ball.known
            and (w.ball.x > w.pose.x or by_own_goal_line(w.ball, p) or near_own_line(w.ball, p))
            and math.hypot(w.ball.x - OWN_GOAL[0], w.ball.y - OWN_GOAL[1]) < DANGER_DISTANCE)


def pass_open(w: SoccerWorld) -> bool:
    """The pass play fits: the striker with a known ball short of the attacking zone, a
    live supporter, and no pass play in the last PASS_EVERY seconds."""
    return (w.role is Role.STRIKER and w.ball.known and w.ball.x < PASS_ZONE_X
            and w.supporter is not None and w.time - w.last_pass > PASS_EVERY)


def pass_spot(ball_x: float, ball_y: float) -> tuple[float, float]:
    """Where the supporter receives: 900 mm up the field on the other lane (both robots
    compute it from their own ball at the start of the play)."""
    return min(ball_x + 900.0, 1800.0), (-600.0 if ball_y > 0.0 else 600.0)


CONDITIONS: dict[str, Callable[[SoccerWorld], bool]] = {
    f.__name__: f for f in (ball_known, kickable, ball_in_zone, shot_coming, ball_dangerous,
                            pass_open)
}


def register_conditions(registry: Registry, world: SoccerWorld) -> None:
    for name, fn in CONDITIONS.items():
        registry.condition(name, lambda fn=fn: fn(world))
