"""A tournament: N seeded matches of one team config against another, sides swapped on odd
seeds, played on a backend (local process pool or Ray cluster), every finished match
appended to the results file, so that a run resumes where it stopped.

A match is a pure function of (seed, configs, half duration, halves, perception, lighting): its row is
the same on any backend, and a row in the results file is never played again.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

from spqr.experiments.errors import TournamentError
from spqr.experiments.match import MatchConfig
from spqr.experiments.pool import run_on_pool
from spqr.experiments.ray_backend import run_on_ray
from spqr.experiments.results import ResultsFile
from spqr.experiments.tournament_job import MatchJob, play_match
from spqr.robot.team import team_config_path
from spqr.sim.lighting_schedule import match_lighting

RowCallback = Callable[[MatchJob, dict[str, Any]], None]
LostCallback = Callable[[list[MatchJob]], None]
Backend = Callable[[list[MatchJob], RowCallback, LostCallback], None]
RESULTS_NAME = "matches.jsonl"
IDENTITY = ("red", "blue", "first_side", "half_duration", "halves", "perception", "lighting")
ROW_DEFAULTS = {"lighting": "constant"}  # fields that rows written before them lack


def pool_backend(workers: int) -> Backend:
    return lambda jobs, on_done, on_lost: run_on_pool(jobs, play_match, workers, on_done, on_lost)


def ray_backend(address: str) -> Backend:
    return lambda jobs, on_done, _on_lost: run_on_ray(jobs, play_match, address, on_done)


def team_reference(team: str) -> str:
    """A team name as given; a .toml path made absolute (workers run elsewhere)."""
    path = team_config_path(team)
    return str(path.resolve()) if Path(team).suffix == ".toml" else team


@dataclass(frozen=True, slots=True)
class Tournament:
    """`first` against `second` on `seeds`; the first config plays red on even seeds."""

    first: str
    second: str
    seeds: tuple[int, ...]
    half_duration: float = 600.0
    halves: int = 2
    perception: str = "oracle"
    lighting: str = "constant"

    def __post_init__(self) -> None:
        MatchConfig(half_duration=self.half_duration, halves=self.halves,
                    teams=(self.first, self.second), perception=self.perception,
                    lighting=self.lighting).check()
        if self.perception == "camera":
            match_lighting(self.lighting)  # an unknown light fails here, not in every worker
        if len(set(self.seeds)) != len(self.seeds):
            raise TournamentError("a tournament plays each seed once")
        object.__setattr__(self, "first", team_reference(self.first))
        object.__setattr__(self, "second", team_reference(self.second))

    def job(self, seed: int) -> MatchJob:
        swapped = seed % 2 == 1
        red, blue = (self.second, self.first) if swapped else (self.first, self.second)
        return MatchJob(seed, red, blue, "blue" if swapped else "red", self.half_duration,
                        self.halves, self.perception, self.lighting)

    def jobs(self) -> list[MatchJob]:
        return [self.job(seed) for seed in self.seeds]


def played(tournament: Tournament, rows: list[dict[str, Any]], where: Path) -> dict[int, dict]:
    """The rows of this tournament's seeds, by seed; a row of one of its seeds that another
    tournament played (other configs, sides, length) is an error, not silently mixed in."""
    wanted = {job.seed: job for job in tournament.jobs()}
    out: dict[int, dict] = {}
    for row in rows:
        job = wanted.get(row["seed"])
        if job is None:
            continue
        for name in IDENTITY:
            value = row.get(name, ROW_DEFAULTS.get(name))
            if value != getattr(job, name):
                raise TournamentError(
                    f"{where}: seed {row['seed']} was played with {name} = {value!r}, "
                    f"this tournament has {getattr(job, name)!r}: use another --out folder")
        out[row["seed"]] = row
    return out


@dataclass(slots=True)
class Callbacks:
    """Callbacks for a live display: `started(done, total)`, `finished(row)`, `lost(jobs)`."""

    started: Callable[[int, int], None] = lambda _done, _total: None
    finished: Callable[[dict[str, Any]], None] = lambda _row: None
    lost: LostCallback = lambda _jobs: None


def run_tournament(tournament: Tournament, out: Path, backend: Backend,
                   callbacks: Callbacks | None = None) -> list[dict[str, Any]]:
    """Play the matches missing from `out/matches.jsonl`; all its rows of this tournament,
    in seed order."""
    callbacks = callbacks or Callbacks()
    results = ResultsFile(out / RESULTS_NAME)
    done = played(tournament, results.load(), results.path)
    missing = [job for job in tournament.jobs() if job.seed not in done]
    callbacks.started(len(done), len(tournament.seeds))
    if missing:
        backend(missing, partial(_record, results, done, callbacks), callbacks.lost)
    return [done[seed] for seed in tournament.seeds]


def _record(results: ResultsFile, done: dict[int, dict], callbacks: Callbacks, job: MatchJob,
            row: dict[str, Any]) -> None:
    results.append(row)
    done[job.seed] = row
    callbacks.finished(row)
