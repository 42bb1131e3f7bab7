"""Gait benchmark (MuJoCo): speeds, stability, falls and goal coverage of the ERS-7 gaits.

Every figure sits beside a baseline of the same run: optimised `normal` vs the hand-set
`normal_handset`, `goalkeeper` vs `normal`, and Kohl & Stone's learned ERS-210 walk
(291 mm/s, "Policy gradient reinforcement learning for fast quadrupedal locomotion",
ICRA 2004) as a cited number. Trials repeat over three carpet frictions; spreads are over
those. Run: python -m benchmarks.gait
"""

from __future__ import annotations

import os
import statistics

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402

from benchmarks.common import Figure, measure, report  # noqa: E402
from spqr.control.actions import load_actions  # noqa: E402
from spqr.control.gait import GaitParameters, load_gaits  # noqa: E402
from spqr.control.mujoco.harness import WalkMetrics, request_tour, walk_trial  # noqa: E402
from spqr.control.mujoco.model import Carpet  # noqa: E402
from spqr.control.mujoco.trials import (  # noqa: E402
    block_coverage,
    gaze_while_walking,
    kick_effect,
    stance_coverage,
)
from spqr.control.walk import WalkRequest  # noqa: E402
from spqr.representations.motion import KickType  # noqa: E402

KOHL_STONE_2004 = 291.0  # mm/s, ERS-210, learned walk (cited; cannot be run here)
FRICTIONS = (0.8, 1.0, 1.2)
SECONDS = 30.0
SIM_DEFAULT_KICK = 2200.0  # mm/s, spqr.sim.params hand-set forward kick before calibration


def trials(gait: GaitParameters, request: WalkRequest) -> list[WalkMetrics]:
    return [walk_trial(gait, request, SECONDS, carpet=Carpet(friction=mu)) for mu in FRICTIONS]


def mean(ms: list[WalkMetrics], key: str) -> float:
    return float(np.mean([abs(getattr(m, key)) for m in ms]))


def spread(ms: list[WalkMetrics], key: str) -> dict[str, float]:
    values = [abs(getattr(m, key)) for m in ms]
    return {"min": min(values), "median": statistics.median(values), "max": max(values)}


def falls_per_minute(groups: list[list[WalkMetrics]]) -> float:
    ms = [m for g in groups for m in g]
    return sum(m.falls for m in ms) / (sum(m.seconds for m in ms) / 60.0)


def main() -> None:
    gaits = load_gaits()
    normal, handset, keeper = gaits["normal"], gaits["normal_handset"], gaits["goalkeeper"]
    keeper_handset = gaits["goalkeeper_handset"]
    equal = {n: trials(g, WalkRequest(300.0, 0, 0)) for n, g in (("normal", normal),
                                                                  ("handset", handset))}
    fwd = {n: trials(g, WalkRequest(g.max_forward, 0, 0))
           for n, g in (("normal", normal), ("handset", handset), ("goalkeeper", keeper))}
    slow = 150.0  # mm/s both gaits walk: stability is compared at equal speed
    steady = {n: trials(g, WalkRequest(slow, 0, 0)) for n, g in (
        ("normal", normal), ("goalkeeper", keeper), ("goalkeeper_handset", keeper_handset))}
    turn = {n: trials(g, WalkRequest(0, 0, g.max_turn))
            for n, g in (("normal", normal), ("goalkeeper", keeper))}
    side = {n: trials(g, WalkRequest(0, g.max_side, 0))
            for n, g in (("normal", normal), ("goalkeeper", keeper))}
    width = {n: stance_coverage(g) for n, g in (("normal", normal), ("goalkeeper", keeper))}
    actions = load_actions()
    blocks = {b: block_coverage(actions["block", b], keeper) for b in ("center", "left")}
    kicks = {k.value: kick_effect(actions["kick", k.value], normal) for k in KickType}
    gaze = {n: gaze_while_walking(g, WalkRequest(slow, 0, 0)) for n, g in (
        ("normal", normal), ("goalkeeper", keeper), ("handset", handset))}
    tours = {n: [request_tour(g, np.random.default_rng(seed)) for seed in range(3)]
             for n, g in (("normal", normal), ("goalkeeper", keeper))}
    realtime = measure(lambda: walk_trial(normal, WalkRequest(300, 0, 0), 10.0), repeats=3)

    f = []
    f.append(Figure("normal forward speed", mean(fwd["normal"], "forward"), "mm/s",
                    "Kohl & Stone 2004 ERS-210 (cited)", KOHL_STONE_2004,
                    spread(fwd["normal"], "forward"), ">= 300 mm/s, no falls"))
    f.append(Figure("normal (optimised) forward", mean(fwd["normal"], "forward"), "mm/s",
                    "normal_handset forward", mean(fwd["handset"], "forward"),
                    spread(fwd["handset"], "forward"), "ratio > 1"))
    f.append(Figure("normal (optimised) falls", falls_per_minute([fwd["normal"]]), "/min",
                    "normal_handset falls", falls_per_minute([fwd["handset"]]), {}, "0"))
    f.append(Figure("normal (optimised) forward @300 mm/s asked", mean(equal["normal"], "forward"),
                    "mm/s", "normal_handset @300 mm/s asked", mean(equal["handset"], "forward"),
                    spread(equal["handset"], "forward"), "same request"))
    f.append(Figure("goalkeeper (optimised) camera height std @150",
                    mean(steady["goalkeeper"], "camera_height_std"), "mm",
                    "goalkeeper_handset @150", mean(steady["goalkeeper_handset"],
                                                    "camera_height_std"),
                    spread(steady["goalkeeper_handset"], "camera_height_std"), "ratio < 1"))
    f.append(Figure("goalkeeper (optimised) forward @150 asked",
                    mean(steady["goalkeeper"], "forward"), "mm/s", "goalkeeper_handset @150",
                    mean(steady["goalkeeper_handset"], "forward"),
                    spread(steady["goalkeeper_handset"], "forward")))
    f.append(Figure("goalkeeper forward speed", mean(fwd["goalkeeper"], "forward"), "mm/s",
                    "normal forward speed", mean(fwd["normal"], "forward"),
                    spread(fwd["goalkeeper"], "forward"), "speed traded for stability"))
    for key, label in (("camera_height_std", "camera height std"), ("roll_std", "roll std"),
                       ("pitch_std", "pitch std")):
        unit = "mm" if key.startswith("camera") else "deg"
        f.append(Figure(f"goalkeeper {label} @150 mm/s", mean(steady["goalkeeper"], key), unit,
                        f"normal {label} @150 mm/s", mean(steady["normal"], key),
                        spread(steady["goalkeeper"], key), "ratio < 1 (more stable)"))
    f.append(Figure("goalkeeper falls", falls_per_minute(list(g for n, g in
                    [("f", fwd["goalkeeper"]), ("s", steady["goalkeeper"]),
                     ("t", turn["goalkeeper"]), ("y", side["goalkeeper"])])), "/min",
                    "normal falls", falls_per_minute([fwd["normal"], steady["normal"],
                                                      turn["normal"], side["normal"]]),
                    {}, "0"))
    f.append(Figure("goalkeeper gaze error tracking a point @150", gaze["goalkeeper"].mean, "deg",
                    "normal gaze error @150", gaze["normal"].mean,
                    {"p95": gaze["goalkeeper"].p95, "baseline_p95": gaze["normal"].p95},
                    "ratio < 1"))
    f.append(Figure("normal (optimised) gaze error @150", gaze["normal"].mean, "deg",
                    "normal_handset gaze error @150", gaze["handset"].mean,
                    {"p95": gaze["normal"].p95, "baseline_p95": gaze["handset"].p95}))
    def tour_falls(n: str) -> float:
        return sum(f for f, _ in tours[n]) / (sum(t for _, t in tours[n]) / 60.0)

    f.append(Figure("goalkeeper falls, random request tour (3 x 60 s)", tour_falls("goalkeeper"),
                    "/min", "normal falls, same tour", tour_falls("normal"), {}, "0"))
    f.append(Figure("goalkeeper turn rate", mean(turn["goalkeeper"], "turn"), "rad/s",
                    "normal turn rate", mean(turn["normal"], "turn"),
                    spread(turn["goalkeeper"], "turn")))
    f.append(Figure("goalkeeper side speed", mean(side["goalkeeper"], "side"), "mm/s",
                    "normal side speed", mean(side["normal"], "side"),
                    spread(side["goalkeeper"], "side")))
    f.append(Figure("goalkeeper walking width", width["goalkeeper"].width, "mm",
                    "normal walking width", width["normal"].width, {}, "ratio > 1"))
    f.append(Figure("centre block goal coverage", blocks["center"].goal_fraction * 800, "mm",
                    "goalkeeper walking coverage", width["goalkeeper"].goal_fraction * 800,
                    {"goal": 800.0, "fraction": blocks["center"].goal_fraction}, "of 800 mm"))
    f.append(Figure("left block reach (left of where the keeper stood)", blocks["left"].left,
                    "mm", "centre block half width", blocks["center"].left,
                    {"right_reach": -blocks["left"].right, "fell": float(blocks["left"].fell)}))
    for k, e in kicks.items():
        f.append(Figure(f"kick {k} ball speed", e.speed_mean, "mm/s",
                        "sim hand-set forward kick (pre-calibration)", SIM_DEFAULT_KICK,
                        {"std": e.speed_std, "direction_deg": e.direction_mean,
                         "direction_std_deg": e.direction_std, "hit_rate": e.hit_rate,
                         "falls": float(e.falls), "max_tilt_deg": e.max_tilt,
                         "window_x": list(actions["kick", k].window.x),
                         "window_y": list(actions["kick", k].window.y)}))
    f.append(Figure("MuJoCo walk, wall time per simulated s", realtime.median / 10.0, "s",
                    "real time", 1.0, {"min": realtime.min / 10, "max": realtime.max / 10}))
    extra = {
        "frictions": FRICTIONS, "seconds_per_trial": SECONDS,
        "forward": {n: [m.as_dict() for m in ms] for n, ms in fwd.items()},
        "blocks": {b: c.as_dict() for b, c in blocks.items()},
        "stances": {n: c.as_dict() for n, c in width.items()},
        "kicks": {k: e.as_dict() for k, e in kicks.items()},
        "citation": "N. Kohl, P. Stone, Policy gradient reinforcement learning for fast "
                    "quadrupedal locomotion, ICRA 2004 (291 mm/s, ERS-210)",
    }
    report("gait", f, seed=None, extra=extra)


if __name__ == "__main__":
    main()
