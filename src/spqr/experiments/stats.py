"""Per-robot match statistics for the summary table: distance, touches, kicks, falls, penalty time,
and what the robot's stack did: localization error, roles held, plans run."""

from __future__ import annotations

from collections import Counter
from typing import Any

import numpy as np

from spqr.experiments.percept_quality import BallQuality
from spqr.replay.rounding import round_value
from spqr.representations.game import GamePhase, GameState, Penalty, TeamColor
from spqr.sim import state as S
from spqr.sim.world import World


class MatchStats:
    """Counters of one match's robots: the world keeps distance, touches and kicks; the time
    spent penalized is summed here frame by frame."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.names = [f"{s.team.value} {s.number}" for s in world.slots]
        self.penalized_seconds = np.zeros(len(world))
        self.error_sum = np.zeros(len(world))    # localization error (mm) summed over frames
        self.error_frames = np.zeros(len(world), dtype=np.int64)
        self.roles: list[Counter[str]] = [Counter() for _ in range(len(world))]
        self.plans = [0] * len(world)
        self.truth_modules: list[list[str]] = [[] for _ in range(len(world))]
        self.sight: list[dict[str, str | None]] = [{} for _ in range(len(world))]
        self.ball = BallQuality(len(world))

    def record(self, dt: float) -> None:
        """dt s more for every robot penalized now (the others' sums stay as they are)."""
        for i, posture in enumerate(self.world.robots[:, S.POSTURE].tolist()):
            if posture == S.POSTURE_PENALIZED:
                self.penalized_seconds[i] += dt

    def observe(self, i: int, error: float | None, role: str | None, plans: int | None) -> None:
        """One cognition frame of play of robot i: its pose error when it estimates its pose
        (None when it reads the truth), its role, the plans it has started so far."""
        if error is not None:
            self.error_sum[i] += error
            self.error_frames[i] += 1
        if role is not None:
            self.roles[i][role] += 1
        if plans is not None:
            self.plans[i] = plans

    def main_role(self, i: int) -> str:
        """The role held most often, with its share of the frames: `striker 64%`."""
        if not self.roles[i]:
            return ""
        role, frames = self.roles[i].most_common(1)[0]
        return f"{role} {100 * frames / sum(self.roles[i].values()):.0f}%"

    @property
    def distance(self) -> np.ndarray:
        return self.world.distance_walked

    @property
    def touches(self) -> np.ndarray:
        return self.world.touch_count

    @property
    def kicks(self) -> np.ndarray:
        return self.world.kick_count

    def rows(self) -> list[dict[str, Any]]:
        """Per robot; `loc_error_mm` is None for a robot that reads its pose from the truth,
        `truth` names its modules that read a truth representation, `role` and `plans` are
        empty for stacks without role assignment or plans; `percepts` (oracle or camera) and
        `segmenter` (None with oracle percepts) say how it saw, `ball_recall` and
        `false_balls_per_min` how well it saw the ball (`spqr.experiments.percept_quality`)."""
        return [{"robot": name, "distance_m": round(float(self.distance[i]) / 1000.0, 1),
                 "touches": int(self.touches[i]), "kicks": int(self.kicks[i]),
                 "falls": self.world.falls(i),
                 "penalized_s": round(float(self.penalized_seconds[i]), 1),
                 "loc_error_mm": (round(float(self.error_sum[i] / self.error_frames[i]))
                                  if self.error_frames[i] else None),
                 "role": self.main_role(i), "plans": self.plans[i],
                 "truth": self.truth_modules[i],
                 "ball_recall": self.ball.recall(i),
                 "false_balls_per_min": self.ball.false_per_minute(i)} | self.sight[i]
                for i, name in enumerate(self.names)]


NAME = {member: member.value for kind in (GamePhase, TeamColor, Penalty) for member in kind}
"""The game's enums by value (an Enum's `value` is a Python property: ~15 reads a frame)."""


def game_record(game: GameState) -> dict[str, Any]:
    """The game state as the replay stores it each frame: compact, every field kept."""
    return {
        "phase": NAME[game.phase], "first_half": game.first_half,
        "secs_remaining": round_value(game.secs_remaining, 2), "kickoff_team": NAME[game.kickoff_team],
        "last_event": game.last_event,
        "drop_in_team": NAME[game.drop_in_team] if game.drop_in_team else None,
        "secs_since_drop_in": round_value(game.secs_since_drop_in, 2),
        "teams": [{"color": NAME[t.color], "score": t.score,
                   "defends_positive_x": t.defends_positive_x,
                   "players": [[NAME[p.penalty], round_value(p.secs_till_unpenalized, 1)]
                               for p in t.players]} for t in game.teams],
    }
