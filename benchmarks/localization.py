"""Monte Carlo localization of the spqr team: error against the simulator's truth with the
oracle's and with camera percepts under the honest defaults, beside odometry-only dead
reckoning and the same filter in the `ideal` simulator; kidnap recovery; time per update,
compiled observation kernel vs its pure-numpy reference. Run: python -m benchmarks localization
(`SPQR_LOC_SOURCES=oracle` or `=camera`: one source, into localization_<source>.json).

Accuracy: the red team is `spqr` (Monte Carlo localization, the head glancing at landmarks
while the pose is uncertain), the blue team the baseline; per percept source (`oracle`, and
`camera`: rendered images through the spqr team's dynamic segmentation) over SEEDS (held out,
docs/experiments.md: never used for tuning; 150101-150125, the seeds of before 2026-12-18,
were looked at while tuning and are held out no more; 150130-150144 were run once each, on
the filter of before the refit of session 11, 150145-150150 once on d5096d4, before the
goal detector's cut sides, 150163-150168 once on 780f433 with it, 150187-150192 once
with `donut_near` 0.5 ungated (branch camloc-near, docs/localization.md), and 150193-150198
once, both sources, with the near-donut gate at `donut_near` 0.5, not main's default;
150200-150205 once, both sources, the same on 8cf5732),
one half of HALF seconds each, every
cognition frame of PLAYING, the position and heading error of every red robot on the field. The honest
defaults (issue #12: odometry with its measured scale errors, body sway moving the camera,
correlated percept errors, confusions and false percepts); the `ideal` fidelity preset (the
kind simulator of before) on the oracle seeds is the same-run comparison. The dead-reckoning
baseline integrates the same robots' odometry from their true pose and is given the truth
again whenever the referee moves a robot (start of play, kick-off placement, penalty
return): a generous baseline, which knows every kidnapping that the filter has to find.

Kidnapping: KIDNAPS times per seed a red robot is teleported to a random pose on the field;
the time until its error stays under BOUND for a second, beside (oracle) the same team with
sensor resetting turned off (`ablations/spqr_no_resetting`), capped at RECOVERY_LIMIT; a
kidnap cut short by a penalty of that robot or a goal is left out and counted (`cut_short`).

Speed: one robot's frames (odometry and percepts) recorded from a match (SPEED_SEED),
replayed through the filter with the numba kernel and with the numpy reference of the
observation model; the rest of the update (motion, resampling, resetting, estimate) is the
same code in both.
"""

from __future__ import annotations

import math
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from benchmarks.common import Figure, measure, report  # noqa: E402
from spqr.experiments.match import Match, MatchConfig  # noqa: E402
from spqr.field import FIELD, normalize_angle  # noqa: E402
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

SEEDS = {"oracle": tuple(range(150151, 150163)), "camera": tuple(range(150163, 150169))}
HALF = {"oracle": 60.0, "camera": 30.0}  # s of PLAYING per match
KIDNAPS = {"oracle": 5, "camera": 3}  # per seed
SPEED_SEED = 11  # development seed of the recorded frames the filter update is timed on
TEAM = "spqr"
NO_RESETTING = "ablations/spqr_no_resetting"
RED = range(4)
TELEPORT = 150.0  # mm the truth moves in one frame beyond what any walk does: a placement
TIMED_FRAMES = 600
RECOVERY_LIMIT = 10.0  # s: a robot not found again by then counts as this
BOUND = 300.0  # mm: "found again"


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


def match_errors(seed: int, perception: str = "oracle", fidelity: str = "honest",
                 team: str = TEAM, half: float | None = None) -> dict[str, list]:
    """Per frame and red robot on the field: the MCL position error (mm) and heading error
    (rad), whether the pose said it was valid, the dead-reckoning error, and the error of
    odometry integrated from the start pose only (never re-anchored)."""
    match = Match(MatchConfig(seed=seed, half_duration=half or HALF[perception], halves=1,
                              teams=(team, "baseline"), perception=perception,
                              fidelity=fidelity))
    out: dict[str, list] = {"mcl": [], "heading": [], "valid": [], "dead": [], "blind": []}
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
                out["mcl"].append(math.hypot(pose.x - truth.x, pose.y - truth.y))
                out["heading"].append(abs(normalize_angle(pose.theta - truth.theta)))
                out["valid"].append(pose.valid)
                out["dead"].append(math.hypot(r.x - truth.x, r.y - truth.y))
                out["blind"].append(math.hypot(b.x - truth.x, b.y - truth.y))
    return out


def kidnap_recoveries(seed: int, perception: str = "oracle", fidelity: str = "honest",
                      team: str = TEAM, trials: int | None = None,
                      limit: float = RECOVERY_LIMIT) -> list[float | None]:
    """Seconds until a red robot teleported to a random pose (odometry does not see it) is
    within BOUND of the truth for a whole second again; `limit` when it never is; None for
    a trial cut short, the robot penalized or play stopped (a goal) before either: the
    referee then moves robots too, and what follows measures another kidnapping."""
    trials = trials or KIDNAPS[perception]
    match = Match(MatchConfig(seed=seed, half_duration=trials * (limit + 4.0) + 10.0, halves=1,
                              teams=(team, "baseline"), perception=perception,
                              fidelity=fidelity))
    rng = np.random.default_rng(seed)
    out: list[float | None] = []
    for trial in range(trials):
        while match.referee.state.phase is not GamePhase.PLAYING and not match.referee.finished:
            match.step(record=False)
        if match.referee.finished:
            break
        for _ in range(90):  # 3 s to settle
            match.step(record=False)
        i = trial % 4
        if match.world.robots[i, S.POSTURE] == S.POSTURE_PENALIZED:
            continue
        match.world.place_robot(i, rng.uniform(-2400, 2400), rng.uniform(-1500, 1500),
                                rng.uniform(-math.pi, math.pi))
        out.append(recovery_seconds(match, i, limit))
    return out


def recovery_seconds(match: Match, i: int, limit: float) -> float | None:
    """Robot i's time to be found again after its kidnapping (`kidnap_recoveries`)."""
    good = 0
    for k in range(round(30 * limit)):
        match.step(record=False)
        if (match.referee.state.phase is not GamePhase.PLAYING
                or match.world.robots[i, S.POSTURE] == S.POSTURE_PENALIZED):
            return None
        bb = match.agents[i].blackboard
        pose, truth = bb[RobotPose], bb[GroundTruthPose]
        good = good + 1 if math.hypot(pose.x - truth.x, pose.y - truth.y) < BOUND else 0
        if good >= 30:
            return (k + 1 - 30) / 30
    return limit


def recorded_frames(seed: int = SPEED_SEED, robot: int = 2) -> list[tuple]:
    """(odometry delta, landmark percept, line percept) of one robot's PLAYING frames."""
    match = Match(MatchConfig(seed=seed, half_duration=30.0, halves=1,
                              teams=(TEAM, "baseline")))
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


def accuracy(perception: str, fidelity: str) -> tuple[dict[str, np.ndarray], list[dict]]:
    """Every frame's errors over the seeds of one percept source and fidelity, per seed means."""
    runs = [(seed, match_errors(seed, perception, fidelity)) for seed in SEEDS[perception]]
    joined = {k: np.array([v for _, r in runs for v in r[k]]) for k in runs[0][1]}
    per_seed = [{"seed": seed, "frames": len(r["mcl"]), "mcl_mean": float(np.mean(r["mcl"])),
                 "heading_mean_deg": math.degrees(float(np.mean(r["heading"]))),
                 "dead_reckoning_mean": float(np.mean(r["dead"]))} for seed, r in runs]
    return joined, per_seed


def accuracy_figures(tag: str, e: dict[str, np.ndarray], ideal: dict[str, np.ndarray] | None,
                     per_seed: list[dict]) -> list[Figure]:
    means = [s["mcl_mean"] for s in per_seed]
    mcl, heading = e["mcl"], np.degrees(e["heading"])
    figures = [
        Figure(f"[{tag}] MCL position error, mean", float(mcl.mean()), "mm",
               "dead reckoning (re-anchored at placements)", float(e["dead"].mean()),
               spread=spread(mcl) | {"seed_means_min": min(means), "seed_means_max": max(means)},
               target="<= 60 mm"),
        Figure(f"[{tag}] MCL heading error, mean", float(heading.mean()), "deg",
               "the same, median", float(np.median(heading)), spread=spread(heading),
               target="<= 5 deg"),
        Figure(f"[{tag}] MCL position error (vs odometry from the kick-off pose only)",
               float(mcl.mean()), "mm", "odometry from the first kick-off, never re-anchored",
               float(e["blind"].mean()), target="<< 1"),
    ]
    if ideal is not None:
        figures.append(Figure(f"[{tag}] MCL position error, mean (vs the ideal simulator)",
                              float(mcl.mean()), "mm", "same filter, `ideal` fidelity",
                              float(ideal["mcl"].mean()),
                              spread={"ideal_heading_mean_deg":
                                      float(np.degrees(ideal["heading"]).mean())}))
    return figures


def recoveries(perception: str, team: str = TEAM) -> tuple[np.ndarray, int]:
    """The recovery times of the kidnaps over the seeds of a percept source, and how many
    kidnaps were cut short (`kidnap_recoveries`)."""
    trials = [t for seed in SEEDS[perception] for t in kidnap_recoveries(seed, perception,
                                                                          team=team)]
    return np.array([t for t in trials if t is not None]), trials.count(None)


def recovery_figure(tag: str, recover: np.ndarray, stuck: np.ndarray | None,
                    interrupted: int) -> Figure:
    return Figure(f"[{tag}] kidnap recovery time, median", float(np.median(recover)), "s",
                  "same filter without sensor resetting" if stuck is not None else
                  "recovery time, 95th percentile",
                  float(np.median(stuck)) if stuck is not None else
                  float(np.percentile(recover, 95)),
                  spread={"mean": float(recover.mean()), "p95": float(np.percentile(recover, 95)),
                          "max": float(recover.max()), "kidnaps": len(recover),
                          "not_recovered": int(np.sum(recover >= RECOVERY_LIMIT)),
                          "cut_short": interrupted},
                  target="<= 2 s")


def main() -> None:
    start, cpu_start, load_start = time.perf_counter(), time.process_time(), os.getloadavg()
    sources = os.environ.get("SPQR_LOC_SOURCES", "oracle,camera").split(",")
    figures, extra = [], {"seeds": {p: list(SEEDS[p]) for p in sources}, "team": TEAM,
                          "half_seconds": {p: HALF[p] for p in sources}}
    ideal = accuracy("oracle", "ideal")[0] if "oracle" in sources else None
    for perception in sources:
        e, per_seed = accuracy(perception, "honest")
        figures += accuracy_figures(perception, e, ideal if perception == "oracle" else None,
                                    per_seed)
        recover, interrupted = recoveries(perception)
        stuck = recoveries(perception, NO_RESETTING)[0] if perception == "oracle" else None
        figures.append(recovery_figure(perception, recover, stuck, interrupted))
        valid = e["valid"].astype(bool)
        extra[perception] = {
            "per_seed": per_seed, "valid_share": float(valid.mean()),
            "mcl_spread_when_valid": spread(e["mcl"][valid]) | {"mean": float(e["mcl"][valid].mean())},
            "dead_reckoning_spread": spread(e["dead"]), "recovery_seconds": recover.tolist(),
            "recovery_seconds_without_resetting": stuck.tolist() if stuck is not None else None}
    if ideal is not None:
        extra["ideal_oracle"] = {"mcl_mean": float(ideal["mcl"].mean()),
                                 "heading_mean_deg": float(np.degrees(ideal["heading"]).mean()),
                                 "mcl_spread": spread(ideal["mcl"])}
    frames = recorded_frames()
    fast = measure(update_runner(frames, False), repeats=7, warmup=1)
    slow = measure(update_runner(frames, True), repeats=3, warmup=1)
    fast_ms, slow_ms = fast.median / len(frames) * 1e3, slow.median / len(frames) * 1e3
    figures.append(Figure("filter update (150 particles), per robot and frame", fast_ms, "ms",
                          "same filter, numpy reference observation model", slow_ms,
                          spread={"min": fast.min / len(frames) * 1e3,
                                  "max": fast.max / len(frames) * 1e3}, target="<= 0.3 ms"))
    extra["timed_frames"] = len(frames)
    extra["wall_seconds"] = time.perf_counter() - start
    extra["cpu_seconds"] = time.process_time() - cpu_start
    extra["load_average_1min"] = {"start": load_start[0], "end": os.getloadavg()[0]}
    # one source alone (two processes on two cores) writes a file of its own
    name = "localization" if set(sources) == set(SEEDS) else "localization_" + "_".join(sources)
    report(name, figures, seed=SEEDS[sources[0]][0], extra=extra)


if __name__ == "__main__":
    main()
