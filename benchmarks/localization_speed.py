"""The `monte_carlo` module's update on the recorded inputs of every robot of a match, and the
bit-for-bit check of a speed-up of the localization code (issue 18 item 3).

A spqr v spqr match on oracle percepts (SEED, one half of SECONDS, replay written) records
each robot's inputs to `monte_carlo` (odometry, percepts, game state, identity, frame) frame
by frame; fresh modules then replay them, robot after robot, each frame's inputs in the
order the match gave them: the least thread CPU time per update over PASSES passes, beside
the same-run baseline, the recorded match's CPU per robot-frame (every stage). Garbage
collection is off while a pass is timed (the recording's objects are frozen out of it):
a collection would charge the whole recording to whichever update set it off.

Two digests go to the JSON: of every published output (`RobotPose`, `ParticleCloud`) and of
the filter's whole state after every frame (particles, weights, likelihood averages). A change
meant to keep results bit for bit must leave both as they were (docs/speed.md, session 13).
`python -m benchmarks localization_speed [SECONDS]`: ~1 min of CPU at the default 10 s.
"""

from __future__ import annotations

import dataclasses
import gc
import hashlib
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one-core figures

import numpy as np  # noqa: E402

from benchmarks.common import Figure, report  # noqa: E402
from spqr.experiments.match import Match, MatchConfig  # noqa: E402
from spqr.localization.module import MonteCarloLocalization  # noqa: E402
from spqr.localization.params import MclParams  # noqa: E402
from spqr.representations.modeling import ParticleCloud, RobotPose  # noqa: E402

SEED = 150231  # benchmark range, never used for tuning
SECONDS = 10.0
PASSES = 3

Recording = list[tuple[MclParams, list[tuple[Any, ...]]]]  # per robot: params, inputs a frame


def record(seconds: float) -> tuple[Recording, float]:
    """Every robot's monte_carlo inputs of one match, and the match's CPU µs per robot-frame."""
    robots: dict[int, tuple[MclParams, list[tuple[Any, ...]]]] = {}
    update = MonteCarloLocalization.update

    def recorded(module: MonteCarloLocalization, bb: Any) -> None:
        entry = robots.setdefault(id(module), (module.params, []))
        entry[1].append(tuple(bb[kind] for kind in module.requires))
        update(module, bb)

    with tempfile.TemporaryDirectory() as tmp:
        config = MatchConfig(seed=SEED, half_duration=seconds, halves=1, teams=("spqr", "spqr"),
                             perception="oracle", out=Path(tmp) / "match.gz")
        Match(dataclasses.replace(config, half_duration=1.0)).run()  # warm-up
        MonteCarloLocalization.update = recorded
        try:
            start = time.thread_time()
            Match(config).run()
            spent = time.thread_time() - start
        finally:
            MonteCarloLocalization.update = update
    frames = sum(len(inputs) for _, inputs in robots.values())
    return list(robots.values()), spent / frames * 1e6 if frames else float("nan")


def replay(robots: Recording) -> tuple[float, str]:
    """Least thread CPU µs per update over PASSES passes, and the digest of the outputs."""
    best, digest = float("inf"), None
    for _ in range(PASSES):
        outputs, spent, frames = hashlib.sha256(), 0, 0
        for params, inputs in robots:
            module = MonteCarloLocalization(params)
            boards = [dict(zip(module.requires, row, strict=True)) for row in inputs]
            gc.disable()
            start = time.thread_time_ns()
            for board in boards:
                module.update(board)
            spent += time.thread_time_ns() - start
            gc.enable()
            frames += len(boards)
            for board in boards:
                pose, cloud = board[RobotPose], board[ParticleCloud]
                outputs.update(np.array([pose.x, pose.y, pose.theta, pose.deviation, pose.valid,
                                         cloud.cluster_weight, cloud.quality, cloud.resets]))
                outputs.update(np.ascontiguousarray(cloud.particles))
                outputs.update(np.ascontiguousarray(cloud.covariance))
        best = min(best, spent / 1e3 / frames)
        if digest not in (None, outputs.hexdigest()):
            raise SystemExit("localization_speed: two passes over one recording differ")
        digest = outputs.hexdigest()
    return best, digest or ""


def state_digest(robots: Recording) -> str:
    """Digest of each filter's whole state after every frame: particles, weights, averages."""
    state = hashlib.sha256()
    for params, inputs in robots:
        module = MonteCarloLocalization(params)
        for row in inputs:
            module.update(dict(zip(module.requires, row, strict=True)))
            p = module.filter.particles
            for values in (p.x, p.y, p.theta, p.weight):
                state.update(values)
            state.update(np.array([module.filter.w_slow, module.filter.w_fast]))
    return state.hexdigest()


def main(seconds: float = SECONDS) -> None:
    robots, match_us = record(seconds)
    gc.collect()
    gc.freeze()
    us, outputs = replay(robots)
    state = state_digest(robots)
    frames = sum(len(inputs) for _, inputs in robots)
    report("localization_speed", [
        Figure(f"monte_carlo update, recorded inputs ({frames} robot-frames)", us, "us",
               "the recorded match: all stages per robot-frame", match_us)],
        seed=SEED, extra={"seconds": seconds, "passes": PASSES, "robot_frames": frames,
                          "output_digest": outputs, "state_digest": state})
    print(f"digests: outputs {outputs[:16]}, state {state[:16]}")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else SECONDS)
