"""Removal and return of penalised robots: each waits off the field for the penalty time.

A penalised robot is taken off the carpet (the physics ignores it) and comes back at the
side line of its own half: from the robot's view it is kidnapped twice.
"""

from __future__ import annotations

import numpy as np

from spqr.representations.game import Penalty
from spqr.sim import state as S
from spqr.sim.placement import bench_spot, return_spot
from spqr.sim.rules import Rules
from spqr.sim.world import TICK, World


class PenaltyBox:
    """Which robots are out, why, and for how many more ticks."""

    def __init__(self, world: World, rules: Rules) -> None:
        self.world, self.rules = world, rules
        n = len(world)
        self.penalty = [Penalty.NONE] * n
        self.remaining = [0] * n  # ticks; a list: 8 ints cost less than numpy calls each frame

    def is_out(self, i: int) -> bool:
        return self.penalty[i] is not Penalty.NONE

    def seconds_left(self, i: int) -> float:
        return float(self.remaining[i]) * TICK

    def remove(self, i: int, penalty: Penalty) -> None:
        """Take robot i off the field for the rule's penalty time."""
        self.penalty[i] = penalty
        self.remaining[i] = round(self.rules.penalty_time / TICK)
        self.world.set_penalized(i, True)
        self.world.place_robot(i, *bench_spot(self.world, i))

    def count_down(self, ticks: int) -> list[int]:
        """Advance the penalty clocks; returns the robots whose time is up (still out)."""
        if not any(self.remaining):
            return []
        done = []
        for i, left in enumerate(self.remaining):
            if left > 0:
                self.remaining[i] = max(left - ticks, 0)
                if self.remaining[i] == 0:
                    done.append(i)
        return done

    def readmit(self, i: int, attack_sign: int) -> tuple[float, float, float]:
        """Put robot i back at the side line of its own half; returns where it stands."""
        self.penalty[i] = Penalty.NONE
        self.remaining[i] = 0
        self.world.set_penalized(i, False)
        others = [j for j in range(len(self.world)) if j != i and not self.is_out(j)]
        pose = return_spot(self.world, i, attack_sign, self.rules, others)
        self.world.place_robot(i, *pose)
        return pose

    def clear(self) -> list[int]:
        """End every penalty (half time); returns the robots that were out, still benched."""
        out = [i for i in range(len(self.world)) if self.is_out(i)]
        for i in out:
            self.penalty[i] = Penalty.NONE
            self.remaining[i] = 0
            self.world.set_penalized(i, False)
        return out

    def active(self) -> np.ndarray:
        """Robots on the field (not penalised)."""
        return self.world.robots[:, S.POSTURE] != S.POSTURE_PENALIZED
