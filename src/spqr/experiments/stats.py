"""Per-robot match statistics for the summary table: distance, touches, kicks, penalty time."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from spqr.representations.game import GameState, Penalty
from spqr.sim.world import World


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

    def record(self, world: World, game: GameState, dt: float) -> None:
        penalized = {(t.color, n): p.penalty is not Penalty.NONE
                     for t in game.teams for n, p in enumerate(t.players, start=1)}
        for i, slot in enumerate(world.slots):
            if penalized.get((slot.team, slot.number), False):
                self.penalized_seconds[i] += dt
        self.distance = world.distance_walked.copy()
        self.touches = world.touch_count.copy()
        self.kicks = world.kick_count.copy()

    def rows(self) -> list[dict[str, Any]]:
        return [{"robot": name, "distance_m": round(float(self.distance[i]) / 1000.0, 1),
                 "touches": int(self.touches[i]), "kicks": int(self.kicks[i]),
                 "penalized_s": round(float(self.penalized_seconds[i]), 1)}
                for i, name in enumerate(self.names)]


def game_record(game: GameState) -> dict[str, Any]:
    """The game state as the replay stores it each frame: compact, every field kept."""
    return {
        "phase": game.phase.value, "first_half": game.first_half,
        "secs_remaining": round(game.secs_remaining, 2), "kickoff_team": game.kickoff_team.value,
        "last_event": game.last_event,
        "drop_in_team": game.drop_in_team.value if game.drop_in_team else None,
        "secs_since_drop_in": round(game.secs_since_drop_in, 2),
        "teams": [{"color": t.color.value, "score": t.score,
                   "defends_positive_x": t.defends_positive_x,
                   "players": [[p.penalty.value, round(p.secs_till_unpenalized, 1)]
                               for p in t.players]} for t in game.teams],
    }
