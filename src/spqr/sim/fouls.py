"""Watching for the 2005 fouls an automatic referee can judge.

Each foul is a situation that must last: the watch keeps per-robot (and per-pair, for
pushing) clocks in ticks and reports the robots whose situation lasted past the rule. The
per-frame pass is the numba kernel in `fouls_kernel`.
"""

from __future__ import annotations

import numpy as np

from spqr.field import ROBOT
from spqr.representations.game import Penalty
from spqr.sim import fouls_kernel as K
from spqr.sim.rules import Rules
from spqr.sim.world import TICK, World

PENALTY_OF_FOUL = {
    K.LEAVING: Penalty.LEAVING_THE_FIELD, K.FALLEN: Penalty.FALLEN,
    K.KEEPER_PUSHING: Penalty.GOALKEEPER_PUSHING, K.PLAYER_PUSHING: Penalty.PLAYER_PUSHING,
    K.HOLDING: Penalty.BALL_HOLDING, K.ILLEGAL_DEFENDER: Penalty.ILLEGAL_DEFENDER,
}


def _ticks(seconds: float) -> int:
    return round(seconds / TICK)


def kernel_geometry(world: World, rules: Rules) -> np.ndarray:
    """Field geometry, chin region, paw positions and rule limits as the kernel's array."""
    f = world.field
    g = np.zeros(K.GEOMETRY_COUNT)
    g[K.G_HALF_LENGTH], g[K.G_HALF_WIDTH] = f.half_length, f.half_width
    g[K.G_AREA_DEPTH], g[K.G_AREA_HALF_WIDTH] = f.penalty_area_depth, f.penalty_area_width / 2
    g[K.G_LEAVE_MARGIN] = rules.leaving_margin
    g[K.G_CHIN_X_MIN], g[K.G_CHIN_X_MAX] = rules.holding_x_min, rules.holding_x_max
    g[K.G_CHIN_HALF_WIDTH] = rules.holding_half_width
    # paws under the leg joints: +-65 mm along the body, +-62.5 mm across (FIELD.md)
    g[K.G_PAW_X], g[K.G_PAW_Y] = ROBOT.shoulder_to_hip / 2, ROBOT.leg_spacing / 2
    g[K.L_HOLD], g[K.L_HOLD_RELEASE] = _ticks(rules.holding_time), _ticks(rules.holding_release)
    g[K.L_KEEPER_PUSH] = _ticks(rules.goalkeeper_push_time)
    g[K.L_PLAYER_PUSH] = _ticks(rules.player_push_time)
    g[K.L_PUSH_RELEASE] = _ticks(rules.push_release)
    g[K.L_FALLEN], g[K.L_MAX_IN_AREA] = _ticks(rules.fallen_time), rules.max_in_penalty_area
    return g


class FoulWatch:
    """Clocks of the lasting situations (holding, pushing, fallen, in the own penalty area)."""

    def __init__(self, world: World, rules: Rules) -> None:
        self.world, self.rules = world, rules
        n = len(world)
        self.geometry = kernel_geometry(world, rules)
        self.keeper = np.array([s.number == 1 for s in world.slots])
        self.hold, self.hold_gap = np.zeros(n, np.int64), np.zeros(n, np.int64)
        self.fallen = np.zeros(n, np.int64)
        self.area_since = np.full(n, -1, np.int64)
        self.push_time, self.push_gap = np.zeros((n, n), np.int64), np.zeros((n, n), np.int64)
        self.last_push = world.push.copy()
        self.fouls = np.zeros(n, np.int64)

    def reset(self) -> None:
        """Forget every running situation (a new kick-off starts afresh)."""
        for clock in (self.hold, self.hold_gap, self.fallen, self.push_time, self.push_gap):
            clock[...] = 0
        self.area_since[:] = -1
        self.last_push[...] = self.world.push

    def forget(self, i: int) -> None:
        """Robot i left or re-entered the field: its own clocks start again."""
        self.hold[i] = self.hold_gap[i] = self.fallen[i] = 0
        self.area_since[i] = -1
        self.push_time[i, :] = 0
        self.push_time[:, i] = 0

    def judge(self, defends_sign: np.ndarray, now: int, ticks: int) -> list[tuple[int, Penalty]]:
        """Advance the clocks by `ticks`; (robot, penalty) for each robot that fouled.

        `defends_sign[i]` is -1 when robot i defends the goal at -x; `now` is the world tick.
        """
        w = self.world
        K.judge_fouls(w.robots, w.ball, defends_sign, self.keeper, self.geometry, now, ticks,
                      w.push, self.last_push, self.push_time, self.push_gap, self.hold,
                      self.hold_gap, self.fallen, self.area_since, self.fouls)
        codes = self.fouls.tolist()  # a list: numpy's any on 8 codes cost ~2.5 us a frame
        return [(i, PENALTY_OF_FOUL[code]) for i, code in enumerate(codes) if code != K.NO_FOUL]
