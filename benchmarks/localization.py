"""Monte Carlo localization: error against the simulator's truth, beside odometry-only dead
reckoning; time per update, compiled observation kernel vs its pure-numpy reference.
Run: python -m benchmarks localization.

Accuracy: the red team is `baseline_mcl` (the baseline with `monte_carlo`), the blue team the
baseline; over SEEDS, one half of HALF seconds each, every cognition frame of PLAYING, the
position error of every red robot on the field. The dead-reckoning baseline integrates the
same robots' odometry from their true pose and is given the truth again whenever the referee
moves a robot (start of play, kick-off placement, penalty return): a generous baseline, which
knows every kidnapping that the filter has to find by itself.

Kidnapping: KIDNAPS times per seed a red robot is teleported to a random pose on the field;
the time until its error stays under BOUND for a second, beside the same filter with sensor
resetting turned off (`localization_no_resetting.toml`), capped at RECOVERY_LIMIT.

Speed: one robot's frames (odometry and percepts) recorded from a match, replayed through the
filter with the numba kernel and with the numpy reference of the observation model; the rest
of the update (motion, resampling, resetting, estimate) is the same code in both.
"""

from __future__ import annotations

import math
import os
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from benchmarks.common import Figure, measure, report  # noqa: E402
from spqr.experiments.match import Match, MatchConfig  # noqa: E402
from spqr.field import FIELD  # noqa: E402
from spqr.localization.field_map import field_map  # noqa: E402
from spqr.localization.filter import MonteCarloFilter  # noqa: E402
from spqr.localization.motion import odometry_delta  # noqa: E402
from spqr.localization.params import MclParams  # noqa: E402
from spqr.localization.percepts import observations  # noqa: E402
from spqr.localization.priors import uniform  # noqa: E402
from spqr.representations.game import GamePhase  # noqa: E402
from spqr.representations.modeling import GroundTruthPose, RobotPose  # noqa: E402
from spqr.representations.motion import OdometryData  # noqa: E402
from spqr.representations.percepts import LandmarkPercept, LinePercept  # noqa: E402
from spqr.sim import state as S  # noqa: E402

SEEDS = (11, 12, 13, 14, 15, 16, 17, 18)
HALF = 90.0  # s of PLAYING per match
RED = range(4)
TELEPORT = 150.0  # mm the truth moves in one frame beyond what any walk does: a placement
TIMED_FRAMES = 600
KIDNAPS = 10  # per seed
RECOVERY_LIMIT = 10.0  # s: a robot not found again by then counts as this
BOUND = 300.0  # mm: "found again"
NO_RESETTING = Path(__file__).parent / "localization_no_resetting.toml"


class DeadReckoning:
    """Odometry integrated from a known pose (team frame)."""

    def __init__(self, truth: GroundTruthPose, odometry: OdometryData) -> None:
        self.x, self.y, self.theta = truth.x, truth.y, truth.theta
        self.last = odometry

    def update(self, odometry: OdometryData) -> None:
        dx, dy, dth = odometry_delta(self.last, odometry)
        self.last = odometry
        c, s = math.cos(self.theta), math.sin(self.theta)
        self.x, self.y = self.x + c * dx - s * dy, self.y + s * dx + c * dy
        self.theta += dth


def match_errors(seed: int, team: str = "baseline_mcl", half: float = HALF,
                 valid: list[bool] | None = None) -> tuple[list[float], list[float], list[float]]:
    """Per frame and red robot on the field (mm): the MCL error, the dead-reckoning error,
    and the error of odometry integrated from the start pose only (never re-anchored);
    `valid`, if given, gets whether each of those MCL poses said it was valid."""
    match = Match(MatchConfig(seed=seed, half_duration=half, halves=1, teams=(team, "baseline")))
    mcl, dead, blind = [], [], []
    reckon: dict[int, DeadReckoning] = {}
    from_start: dict[int, DeadReckoning] = {}
    last_truth: dict[int, tuple[float, float]] = {}
    while not match.referee.finished:
        match.step(record=False)
        playing = match.referee.state.phase is GamePhase.PLAYING
        for i in RED:
            bb = match.agents[i].blackboard
            truth, odometry = bb[GroundTruthPose], bb[OdometryData]
            # off: penalized now, or was when it thought (the frame of its return)
            off = (match.world.robots[i, S.POSTURE] == S.POSTURE_PENALIZED
                   or not FIELD.on_carpet(truth.x, truth.y))
            jumped = math.dist(last_truth.get(i, (1e9, 1e9)), (truth.x, truth.y)) > TELEPORT
            last_truth[i] = (truth.x, truth.y)
            if i not in reckon or jumped or off:
                reckon[i] = DeadReckoning(truth, odometry)
            else:
                reckon[i].update(odometry)
            if i not in from_start:
                if playing:
                    from_start[i] = DeadReckoning(truth, odometry)
            else:
                from_start[i].update(odometry)
            if playing and not off:
                pose, r, b = bb[RobotPose], reckon[i], from_start[i]
                mcl.append(math.hypot(pose.x - truth.x, pose.y - truth.y))
                if valid is not None:
                    valid.append(pose.valid)
                dead.append(math.hypot(r.x - truth.x, r.y - truth.y))
                blind.append(math.hypot(b.x - truth.x, b.y - truth.y))
    return mcl, dead, blind


def kidnap_recoveries(seed: int, team: str = "baseline_mcl", trials: int = KIDNAPS,
                      limit: float = RECOVERY_LIMIT) -> list[float]:
    """Seconds until a red robot teleported to a random pose (odometry does not see it) is
    within BOUND of the truth for a whole second again; `limit` when it never is."""
    match = Match(MatchConfig(seed=seed, half_duration=trials * (limit + 4.0) + 10.0, halves=1,
                              teams=(team, "baseline")))
    rng = np.random.default_rng(seed)
    while match.referee.state.phase is not GamePhase.PLAYING:
        match.step(record=False)
    out = []
    for trial in range(trials):
        for _ in range(90):  # 3 s to settle
            match.step(record=False)
        i = trial % 4
        if match.world.robots[i, S.POSTURE] == S.POSTURE_PENALIZED:
            continue
        match.world.place_robot(i, rng.uniform(-2400, 2400), rng.uniform(-1500, 1500),
                                rng.uniform(-math.pi, math.pi))
        good, frames = 0, round(30 * limit)
        for k in range(frames):
            match.step(record=False)
            bb = match.agents[i].blackboard
            pose, truth = bb[RobotPose], bb[GroundTruthPose]
            good = good + 1 if math.hypot(pose.x - truth.x, pose.y - truth.y) < BOUND else 0
            if good >= 30:
                out.append((k + 1 - 30) / 30)
                break
        else:
            out.append(limit)
    return out


def recorded_frames(seed: int = SEEDS[0], robot: int = 2) -> list[tuple]:
    """(odometry delta, landmark percept, line percept) of one robot's PLAYING frames."""
    match = Match(MatchConfig(seed=seed, half_duration=30.0, halves=1,
                              teams=("baseline_mcl", "baseline")))
    frames, last = [], None
    while not match.referee.finished and len(frames) < TIMED_FRAMES:
        match.step(record=False)
        bb = match.agents[robot].blackboard
        odometry = bb[OdometryData]
        delta = (0.0, 0.0, 0.0) if last is None else odometry_delta(last, odometry)
        last = odometry
        if match.referee.state.phase is GamePhase.PLAYING:
            frames.append((delta, bb[LandmarkPercept], bb[LinePercept]))
    return frames


def update_runner(frames: list[tuple], reference: bool):
    params, field = MclParams(), field_map(False)

    def run() -> None:
        rng = np.random.default_rng(0)
        f = MonteCarloFilter(params, rng, reference=reference)
        f.reset(uniform(params.particles, rng, field.half_length, field.half_width))
        for delta, landmarks, lines in frames:
            f.predict(delta)
            f.correct(observations(landmarks, lines, field, params), field)
            f.estimate()
    return run


def spread(values: np.ndarray) -> dict[str, float]:
    return {"median": float(np.median(values)), "p95": float(np.percentile(values, 95)),
            "max": float(values.max())}


def main() -> None:
    start = time.perf_counter()
    per_seed, mcl_all, dead_all, blind_all, valid_all = [], [], [], [], []
    for seed in SEEDS:
        mcl, dead, blind = match_errors(seed, valid=valid_all)
        mcl_all += mcl
        dead_all += dead
        blind_all += blind
        per_seed.append({"seed": seed, "frames": len(mcl), "mcl_mean": float(np.mean(mcl)),
                         "dead_reckoning_mean": float(np.mean(dead)),
                         "odometry_from_start_mean": float(np.mean(blind))})
    mcl_e, dead_e, blind_e = np.array(mcl_all), np.array(dead_all), np.array(blind_all)
    valid = np.array(valid_all)
    recover = np.array([t for seed in SEEDS for t in kidnap_recoveries(seed)])
    stuck = np.array([t for seed in SEEDS for t in kidnap_recoveries(seed, str(NO_RESETTING))])
    frames = recorded_frames()
    fast = measure(update_runner(frames, False), repeats=7, warmup=1)
    slow = measure(update_runner(frames, True), repeats=3, warmup=1)
    fast_ms, slow_ms = fast.median / len(frames) * 1e3, slow.median / len(frames) * 1e3
    means = [s["mcl_mean"] for s in per_seed]
    figures = [
        Figure("MCL position error, mean", float(mcl_e.mean()), "mm",
               "dead reckoning (re-anchored at placements)", float(dead_e.mean()),
               spread=spread(mcl_e) | {"seed_means_min": min(means), "seed_means_max": max(means)},
               target="< 150 mm"),
        Figure("MCL position error, mean (vs odometry from the kick-off pose only)",
               float(mcl_e.mean()), "mm", "odometry from the first kick-off, never re-anchored",
               float(blind_e.mean()), target="<< 1"),
        Figure("MCL position error, median", float(np.median(mcl_e)), "mm",
               "dead reckoning, median", float(np.median(dead_e)), target="< 100 mm"),
        Figure("MCL position error, 95th percentile", float(np.percentile(mcl_e, 95)), "mm",
               "dead reckoning, 95th percentile", float(np.percentile(dead_e, 95)),
               target="< 300 mm"),
        Figure("kidnap recovery time, median", float(np.median(recover)), "s",
               "same filter without sensor resetting", float(np.median(stuck)),
               spread={"mean": float(recover.mean()), "p95": float(np.percentile(recover, 95)),
                       "max": float(recover.max()),
                       "not_recovered": int(np.sum(recover >= RECOVERY_LIMIT))},
               target="< 3 s"),
        Figure("kidnap recovery time, 95th percentile", float(np.percentile(recover, 95)), "s",
               "without sensor resetting, 95th percentile", float(np.percentile(stuck, 95)),
               target=f"< {RECOVERY_LIMIT:.0f} s (the cap)"),
        Figure("filter update (150 particles), per robot and frame", fast_ms, "ms",
               "same filter, numpy reference observation model", slow_ms,
               spread={"min": fast.min / len(frames) * 1e3, "max": fast.max / len(frames) * 1e3},
               target="<= 0.3 ms"),
    ]
    report("localization", figures, seed=SEEDS[0],
           extra={"seeds": list(SEEDS), "half_seconds": HALF, "per_seed": per_seed,
                  "dead_reckoning_spread": spread(dead_e),
                  "odometry_from_start_spread": spread(blind_e), "timed_frames": len(frames),
                  "valid_share": float(valid.mean()),
                  "mcl_spread_when_valid": spread(mcl_e[valid]) | {"mean": float(mcl_e[valid].mean())},
                  "mcl_spread_when_invalid": (spread(mcl_e[~valid]) | {"mean": float(mcl_e[~valid].mean())})
                  if (~valid).any() else {},
                  "kidnaps": len(recover), "recovery_seconds": recover.tolist(),
                  "recovery_seconds_without_resetting": stuck.tolist(),
                  "wall_seconds": time.perf_counter() - start})


if __name__ == "__main__":
    main()
