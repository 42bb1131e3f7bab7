"""Tournament throughput: matches per hour on 1 and 2 local workers (the scaling ratio), and
the pool's overhead against the same matches played one after the other in this process,
with oracle percepts and with camera perception.
Run: python -m benchmarks tournament (sizes below, set by environment variables).

Matches: the spqr team against itself (the ablations' pairing), one half per match on
development seeds 21..; oracle: SPQR_BENCH_MATCHES (default 4) halves of SPQR_BENCH_HALF
(default 60 s); camera (every robot's image rendered and seen by its own perception,
constant light): SPQR_BENCH_CAMERA_MATCHES (default 2) halves of SPQR_BENCH_CAMERA_HALF
(default 10 s); SPQR_BENCH_PERCEPTIONS picks them (default "oracle,camera"). Matches per hour
scale with the match length: the figure is given for these matches and as simulated minutes
of play per hour. On a machine shared with other work the 2-worker figure measures the cores
left over as much as the pool: the load average is recorded beside it.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

from benchmarks.common import Figure, report
from spqr.experiments.tournament import Tournament, pool_backend, run_tournament
from spqr.experiments.tournament_job import play_match

TEAMS = ("spqr", "spqr")
FIRST_SEED = 21
SIZES = {"oracle": ("SPQR_BENCH_MATCHES", 4, "SPQR_BENCH_HALF", 60.0),
         "camera": ("SPQR_BENCH_CAMERA_MATCHES", 2, "SPQR_BENCH_CAMERA_HALF", 10.0)}


def timed_pool(tournament: Tournament, workers: int) -> float:
    """Wall seconds of the tournament on a fresh pool (fork server start included)."""
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        run_tournament(tournament, Path(out), pool_backend(workers))
        return time.perf_counter() - start


def timed_in_process(tournament: Tournament) -> tuple[float, float]:
    """Wall and CPU seconds of the matches one after the other in this process."""
    start, cpu = time.perf_counter(), time.process_time()
    for job in tournament.jobs():
        play_match(job)
    return time.perf_counter() - start, time.process_time() - cpu


def throughput(perception: str) -> tuple[list[Figure], dict]:
    matches_var, matches_default, half_var, half_default = SIZES[perception]
    matches = int(os.environ.get(matches_var, matches_default))
    half = float(os.environ.get(half_var, half_default))
    tournament = Tournament(*TEAMS, tuple(range(FIRST_SEED, FIRST_SEED + matches)), half, 1,
                            perception)
    warm = play_match(tournament.jobs()[0])  # warm-up: numba caches, plan files
    load_before = os.getloadavg()[0]
    sequential, sequential_cpu = timed_in_process(tournament)
    one = timed_pool(tournament, 1)
    two = timed_pool(tournament, 2)
    load_after = os.getloadavg()[0]
    per_hour = {k: 3600.0 * matches / v for k, v in
                (("sequential", sequential), ("one", one), ("two", two))}
    play_minutes = half / 60.0
    figures = [
        Figure(f"{perception}: matches per hour, 2 workers", per_hour["two"], "matches/h",
               "1 worker", per_hour["one"], target="ratio -> 2 on 2 idle cores"),
        Figure(f"{perception}: matches per hour, 1 worker", per_hour["one"], "matches/h",
               "in-process, one after the other", per_hour["sequential"],
               target="ratio ~1 (pool overhead)"),
        Figure(f"{perception}: play per hour, 2 workers", per_hour["two"] * play_minutes,
               "min", "1 worker", per_hour["one"] * play_minutes),
    ]
    return figures, {
        "matches": matches, "half_seconds": half, "halves": 1,
        "sim_seconds_per_match": warm["sim_seconds"],
        "cpu_seconds_per_match_in_process": sequential_cpu / matches,
        "wall_seconds": {"sequential": sequential, "one_worker": one, "two_workers": two},
        "load_average_1min": {"before": load_before, "after": load_after},
    }


def main() -> None:
    perceptions = os.environ.get("SPQR_BENCH_PERCEPTIONS", "oracle,camera").split(",")
    figures, extra = [], {"teams": TEAMS}
    for perception in perceptions:
        more, extra[perception] = throughput(perception)
        figures += more
    report("tournament", figures, seed=FIRST_SEED, extra=extra)


if __name__ == "__main__":
    main()
