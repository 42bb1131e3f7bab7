"""One tournament match as a job a process pool or a Ray worker runs: a picklable
description in, one JSON-ready results row out (a pure function of the job, but for the
wall-clock time)."""

from __future__ import annotations

import os
import statistics
from collections import Counter
from dataclasses import dataclass
from typing import Any

# One core per match: neither numpy's BLAS nor the camera renderer (spqr.sim.camera) may
# spawn threads of their own in a worker; the pool's workers use the cores.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS",
             "SPQR_RENDER_THREADS"):
    os.environ.setdefault(_var, "1")

import spqr  # noqa: E402
from spqr.experiments.match import Match, MatchConfig  # noqa: E402
from spqr.experiments.possession import Possession  # noqa: E402

SIDES = ("red", "blue")
TIMING_FIELDS = ("wall_seconds",)  # the only fields of a row that vary between runs


@dataclass(frozen=True, slots=True)
class MatchJob:
    """Match `seed` of a tournament: `red` and `blue` are team configs (names in
    spqr/robot/teams or absolute .toml paths), `first_side` the side of the tournament's
    first config."""

    seed: int
    red: str
    blue: str
    first_side: str
    half_duration: float
    halves: int = 2
    perception: str = "oracle"
    lighting: str = "constant"  # the camera's light (a scenario or schedule); oracle: unused

    def describe(self) -> str:
        return f"seed {self.seed} ({self.red} v {self.blue})"


def play_match(job: MatchJob) -> dict[str, Any]:
    """Play the match (no replay) and return its row: the job, the score as `spqr match
    --json` gives it, and per side possession, penalties (and each one's time, robot number
    and kind, to find the play behind them) and localization error."""
    match = Match(MatchConfig(seed=job.seed, half_duration=job.half_duration, halves=job.halves,
                              teams=(job.red, job.blue), perception=job.perception,
                              lighting=job.lighting))
    possession = Possession(match.world)
    result = match.run(progress=possession.sample)
    robots = result.stats.rows()
    fouls = [e for e in result.events if e["kind"] == "penalty"]
    penalties = Counter(e["team"] for e in fouls)
    return {
        "seed": job.seed, "red": job.red, "blue": job.blue, "first_side": job.first_side,
        "half_duration": job.half_duration, "halves": job.halves, "perception": job.perception,
        "lighting": job.lighting, "score": result.score,
        "possession": possession.shares(),
        "penalties": {side: penalties[side] for side in SIDES},
        "penalty_list": {side: [[e["time"], e["player"], e["detail"]] for e in fouls
                                if e["team"] == side] for side in SIDES},
        "penalized_s": {side: round(sum(r["penalized_s"] for r in robots
                                        if r["robot"].startswith(side)), 1) for side in SIDES},
        "loc_error_mm": {side: team_error(robots, side) for side in SIDES},
        "robots": robots, "frames": result.frames, "sim_seconds": round(result.sim_seconds, 3),
        "wall_seconds": round(result.wall_seconds, 2), "spqr_version": spqr.__version__,
    }


def team_error(robots: list[dict[str, Any]], side: str) -> float | None:
    """Mean of the side's robots' mean localization errors (mm); None when all read the truth."""
    errors = [r["loc_error_mm"] for r in robots
              if r["robot"].startswith(side) and r["loc_error_mm"] is not None]
    return round(statistics.fmean(errors), 1) if errors else None
