"""Per-robot match statistics for the summary table: distance, touches, kicks, penalty time."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from spqr.representations.game import GameState, Penalty
from spqr.sim.world import StepEvents, World


@dataclass(slots=True)
class MatchStats:
    names: list[str]
    penalized_seconds: np.ndarray
    distance: np.ndarray = field(default_factory=lambda: np.zeros(0))
    touches: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    kicks: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))

    @classmethod
    def for_world(cls, world: World) -> MatchStats:
        n = len(world)
        return cls([f"{s.team.value} {s.number}" for s in world.slots], np.zeros(n))

    def record(self, world: World, game: GameState, events: StepEvents, dt: float) -> None:
        for i, slot in enumerate(world.slots):
            players = game.team(slot.team).players
            if len(players) >= slot.number and players[slot.number - 1].penalty is not Penalty.NONE:
                self.penalized_seconds[i] += dt
        self.distance = world.distance_walked.copy()
        self.touches = world.touch_count.copy()
        self.kicks = world.kick_count.copy()

    def rows(self) -> list[dict[str, Any]]:
        return [{"robot": name, "distance_m": round(float(self.distance[i]) / 1000.0, 1),
                 "touches": int(self.touches[i]), "kicks": int(self.kicks[i]),
                 "penalized_s": round(float(self.penalized_seconds[i]), 1)}
                for i, name in enumerate(self.names)]
