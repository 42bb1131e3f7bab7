"""What the percepts that localization reads are worth: bearing and distance errors of
beacons and goal posts, theta and rho errors of field lines, against the truth, with the
oracle and with camera perception. The observation models' sigmas (`MclParams`) are fitted
to these figures. Run: python -m benchmarks localization_percepts.

The spqr team (red) plays the baseline under the honest defaults (issue #12: body sway,
correlated errors, confusions); every PLAYING frame, each percept of each red robot on the
field is compared with what its true pose (`GroundTruthPose`) sees: a beacon with the beacon
of its name, a post with the post of its goal and side (the nearer of the two when the side
is unknown), a line segment with the field line that explains it best (within the line
gate of its extent, as the line model associates; `spqr.localization.percept_errors`). A
post of known side that fits the goal's other post is compared with that one and counted as
swapped (`post_side_swapped_share`). Per kind: the robust sigma (1.4826 x
median absolute deviation) beside the oracle's nominal sigma (`OracleConfig`), the median
bias, and the share of outliers (beyond 4 robust sigmas: confusions, false lines, misreads).
Tuning seeds (development range, docs/experiments.md): SEEDS.
"""

from __future__ import annotations

import math
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from benchmarks.common import Figure, report  # noqa: E402
from spqr.experiments.match import Match, MatchConfig  # noqa: E402
from spqr.localization.field_map import field_map  # noqa: E402
from spqr.localization.params import MclParams  # noqa: E402
from spqr.localization.percept_errors import PerceptErrors  # noqa: E402
from spqr.representations.game import GamePhase  # noqa: E402
from spqr.representations.modeling import GroundTruthPose  # noqa: E402
from spqr.representations.percepts import LandmarkPercept, LinePercept  # noqa: E402
from spqr.sim import state as S  # noqa: E402
from spqr.sim.oracle_config import OracleConfig  # noqa: E402

SEEDS = {"oracle": (41, 42), "camera": (41,)}
HALF = {"oracle": 30.0, "camera": 20.0}
RED = range(4)


def collect(seed: int, perception: str, errors: PerceptErrors) -> None:
    match = Match(MatchConfig(seed=seed, half_duration=HALF[perception], halves=1,
                              teams=("spqr", "baseline"), perception=perception))
    gate = MclParams().line_gate
    while not match.referee.finished:
        flips = {t.color: t.defends_positive_x for t in match.referee.state.teams}
        match.step(record=False)
        if match.referee.state.phase is not GamePhase.PLAYING:
            continue
        for i in RED:
            if match.world.robots[i, S.POSTURE] == S.POSTURE_PENALIZED:
                continue
            bb = match.agents[i].blackboard
            errors.add(bb[GroundTruthPose], bb[LandmarkPercept], bb[LinePercept],
                       field_map(flips[match.world.slots[i].team]), gate)


def kinds(e: PerceptErrors) -> dict[str, list[float]]:
    """The error lists by kind; a false line (no field line there) as a pi / 10 m error."""
    false = e.lines_false
    return {"beacon_bearing": e.beacon_bearing, "beacon_log_distance": e.beacon_log_distance,
            "post_bearing": e.post_bearing, "post_log_distance": e.post_log_distance,
            "line_theta": e.line_theta + [math.pi] * false, "line_rho": e.line_rho + [1e4] * false}


def robust(values: list[float]) -> dict[str, float]:
    a = np.array(values)
    med = float(np.median(a))
    sigma = float(1.4826 * np.median(np.abs(a - med)))
    inliers = a[np.abs(a - med) <= 4 * sigma]
    return {"robust_sigma": sigma, "median": med, "std_of_inliers": float(inliers.std()),
            "outlier_share": float(1.0 - len(inliers) / len(a)), "count": len(a)}


def nominal(kind: str) -> float:
    """The oracle's sigma for this kind (OracleConfig defaults)."""
    o = OracleConfig()
    return {"beacon_bearing": o.beacon.bearing_sigma, "beacon_log_distance": o.beacon.distance_ratio,
            "post_bearing": o.goal.bearing_sigma, "post_log_distance": o.goal.distance_ratio,
            "line_theta": o.line.bearing_sigma, "line_rho": float("nan")}[kind]


def main() -> None:
    start = time.perf_counter()
    figures, extra = [], {}
    perceptions = os.environ.get("SPQR_PERCEPT_SOURCES", "oracle,camera").split(",")
    for perception in perceptions:
        errors = PerceptErrors()
        for seed in SEEDS[perception]:
            collect(seed, perception, errors)
        stats = {k: robust(v) for k, v in kinds(errors).items() if v}
        swapped = errors.posts_swapped / max(errors.posts_sided, 1)
        extra[perception] = stats | {"post_side_swapped_share": swapped}
        for kind, st in stats.items():
            figures.append(Figure(f"[{perception}] {kind}, robust sigma", st["robust_sigma"],
                                  "mm" if kind == "line_rho" else "rad or log",
                                  "the oracle's nominal sigma", nominal(kind),
                                  spread={k: v for k, v in st.items() if k != "robust_sigma"}))
    extra["seeds"] = {p: list(SEEDS[p]) for p in perceptions}
    extra["wall_seconds"] = time.perf_counter() - start
    report("localization_percepts", figures, seed=SEEDS[perceptions[0]][0], extra=extra)


if __name__ == "__main__":
    main()
