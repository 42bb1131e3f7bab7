"""Tournaments: tiny ones (one 10 s half per match, seeds 2-3) on the local process pool and on
a real local Ray cluster (tests/conftest.py); a pool worker and a cluster worker killed with
SIGKILL in the middle of a match; a results file cut short by a crash."""

from __future__ import annotations

import json
import multiprocessing
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from spqr.experiments.errors import TournamentError
from spqr.experiments.summary import summarize
from spqr.experiments.tournament import Callbacks, Tournament, pool_backend, run_tournament
from spqr.experiments.tournament_job import TIMING_FIELDS
from spqr.representations.game import Penalty

TEAMS = ("baseline_mcl", "baseline")  # MCL: the matches draw on seeded randomness in numba
SEEDS = (2, 3)
SPQR = [sys.executable, "-c", "from spqr.cli import app; app(prog_name='spqr')"]


def tiny(halves: int = 1) -> Tournament:
    return Tournament(*TEAMS, SEEDS, half_duration=10.0, halves=halves)


def untimed(rows: list[dict]) -> list[dict]:
    return [{k: v for k, v in row.items() if k not in TIMING_FIELDS} for row in rows]


def lines(path) -> list[dict]:
    """The rows of a results file (in the order the matches ended) by seed."""
    return sorted((json.loads(line) for line in path.read_text().splitlines()),
                  key=lambda row: row["seed"])


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> list[dict]:
    """The tiny tournament on two local workers, undisturbed."""
    out = tmp_path_factory.mktemp("reference")
    rows = run_tournament(tiny(), out, pool_backend(2))
    assert lines(out / "matches.jsonl") == rows
    return rows


def test_each_row_has_the_seed_the_configs_and_the_score_sides_swapped_on_odd_seeds(reference):
    even, odd = reference
    assert (even["seed"], even["red"], even["blue"], even["first_side"]) == (2, *TEAMS, "red")
    assert (odd["seed"], odd["red"], odd["blue"], odd["first_side"]) == (3, *TEAMS[::-1], "blue")
    for row in reference:
        assert set(row["score"]) == {"red", "blue"} and row["sim_seconds"] > 10.0
        mcl = row["first_side"]
        truth = "blue" if mcl == "red" else "red"
        assert 0 < row["loc_error_mm"][mcl] < 1000 and row["loc_error_mm"][truth] is None
        shares = [s for s in row["possession"].values() if s is not None]
        assert not shares or sum(shares) == pytest.approx(1.0, abs=1e-3)
        for side in ("red", "blue"):  # each penalty with its time, robot and kind
            fouls = row["penalty_list"][side]
            assert len(fouls) == row["penalties"][side]
            assert all(0 <= t <= row["sim_seconds"] and 1 <= n <= 4 and Penalty(kind)
                       for t, n, kind in fouls)


def test_a_ray_cluster_plays_the_same_matches_as_the_process_pool(ray_cluster, reference,
                                                                  tmp_path):
    run = subprocess.run(SPQR + ["tournament", *TEAMS, "--seeds", "2..3", "--duration", "10",
                                 "--halves", "1", "--ray", ray_cluster.address, "--out",
                                 str(tmp_path), "--json"],
                         env=ray_cluster.env, capture_output=True, text=True, timeout=240)
    assert run.returncode == 0, run.stderr[-3000:]
    assert untimed(lines(tmp_path / "matches.jsonl")) == untimed(reference)
    summary = json.loads(run.stdout)
    assert summary["matches"] == 2
    assert summary["goal_difference"] == summarize(reference, *TEAMS).to_dict()["goal_difference"]
    assert (tmp_path / "tournament.png").stat().st_size > 10_000
    # played by the cluster's workers, not by the driver
    logs = {p.resolve() for p in ray_cluster.temp.glob("session_*/logs/worker-*.out")}
    assert sum(p.read_text().count(":task_name:play_match") for p in logs) >= 2


def kill_first_worker(delay: float, killed: list[int]) -> None:
    """SIGKILL the first pool worker `delay` s after it appears (its match then in flight)."""
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not killed:
        workers = multiprocessing.active_children()
        if workers:
            time.sleep(delay)
            os.kill(workers[0].pid, signal.SIGKILL)
            killed.append(workers[0].pid)
        time.sleep(0.02)


def test_a_killed_workers_match_is_played_again(reference, tmp_path):
    killed: list[int] = []
    lost: list = []
    killer = threading.Thread(target=kill_first_worker, args=(0.5, killed))
    killer.start()
    rows = run_tournament(tiny(), tmp_path, pool_backend(2), Callbacks(lost=lost.extend))
    killer.join()
    assert killed and lost                       # the kill cost at least one match ...
    assert untimed(rows) == untimed(reference)   # ... which was played again, to the same end
    assert untimed(lines(tmp_path / "matches.jsonl")) == untimed(reference)  # once each


def ray_workers_playing(session: int) -> list[int]:
    """Pids of the cluster's worker processes now running a match (Ray titles a worker
    `ray::<task>` while it runs one); only processes of the cluster's own session."""
    pids = []
    for entry in os.scandir("/proc"):
        try:
            title = (Path(entry.path) / "cmdline").read_bytes()
            if entry.name.isdigit() and title.startswith(b"ray::play_match") \
                    and os.getsid(int(entry.name)) == session:
                pids.append(int(entry.name))
        except (OSError, ValueError):
            continue
    return pids


def kill_first_ray_worker(session: int, delay: float, killed: list[int],
                          stop: threading.Event) -> None:
    """SIGKILL the first cluster worker seen playing a match, `delay` s into it."""
    deadline = time.monotonic() + 200
    while time.monotonic() < deadline and not killed and not stop.is_set():
        if pids := ray_workers_playing(session):
            time.sleep(delay)
            if pids[0] in ray_workers_playing(session):  # still on that match
                os.kill(pids[0], signal.SIGKILL)
                killed.append(pids[0])
        time.sleep(0.05)


def test_a_killed_ray_workers_match_is_played_again(ray_cluster, reference, tmp_path):
    killed: list[int] = []
    stop = threading.Event()
    killer = threading.Thread(target=kill_first_ray_worker,
                              args=(ray_cluster.session, 1.0, killed, stop))
    killer.start()
    try:
        run = subprocess.run(SPQR + ["tournament", *TEAMS, "--seeds", "2..3", "--duration",
                                     "10", "--halves", "1", "--ray", ray_cluster.address,
                                     "--out", str(tmp_path), "--json"],
                             env=ray_cluster.env, capture_output=True, text=True, timeout=300)
    finally:
        stop.set()
        killer.join()
    assert run.returncode == 0, run.stderr[-3000:]
    assert killed, "no cluster worker was seen playing a match"
    with pytest.raises(ProcessLookupError):
        os.kill(killed[0], 0)                    # the worker is gone ...
    # ... and its match was played again by another, to the same end, written once
    assert untimed(lines(tmp_path / "matches.jsonl")) == untimed(reference)


def test_resuming_plays_only_the_missing_match(reference, tmp_path):
    first, second = (json.dumps(row) for row in reference)
    # seed 2 done; seed 3 was being written when the machine went down
    (tmp_path / "matches.jsonl").write_text(first + "\n" + second[:len(second) // 2])
    asked = []

    def recording_pool(jobs, on_done, on_lost):
        asked.extend(job.seed for job in jobs)
        pool_backend(1)(jobs, on_done, on_lost)

    rows = run_tournament(tiny(), tmp_path, recording_pool)
    assert asked == [3]
    assert untimed(rows) == untimed(reference)
    assert untimed(lines(tmp_path / "matches.jsonl")) == untimed(reference)
    assert lines(tmp_path / "matches.jsonl")[0] == reference[0]   # kept as it was


def test_a_results_file_of_another_tournament_is_refused(reference, tmp_path):
    (tmp_path / "matches.jsonl").write_text("".join(json.dumps(r) + "\n" for r in reference))
    with pytest.raises(TournamentError, match=r"seed 2 was played with halves = 1.*--out"):
        run_tournament(tiny(halves=2), tmp_path, pool_backend(1))


def test_a_tournament_worker_renders_on_one_thread():
    """One core per match: the pool's workers share the cores, a match must not take two."""
    probe = ("import spqr.experiments.tournament_job\n"
             "from spqr.sim.camera import CameraRenderer\n"
             "print(CameraRenderer().workers)")
    env = {k: v for k, v in os.environ.items() if k != "SPQR_RENDER_THREADS"}
    run = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.split() == ["1"]
