"""The observation models' sigmas fitted to what camera perception delivers.

`measure` plays camera matches (spqr v spqr, honest defaults, development SEEDS, SECONDS of
PLAYING each) and compares every percept of every robot on the field with its true pose
(`spqr.localization.percept_errors`); `configs/localization_measured.toml` holds the
measurement and `configs/localization_fit.toml` the `[params.monte_carlo]` values fitted from
it, which `MclParams()` loads as its defaults. Regenerate both with
`python -m spqr.experiments.localization_fit` (`--refit`: only the fit from the measurement).

The fit, per kind (robust sigma = 1.4826 x median absolute deviation; errors beyond 4 of
them are the outlier floor's business, not the sigma's):
- beacon and post bearing and log distance: the robust sigma, but never below FLOOR: what
  the particle set resolves (with 150 particles a likelihood as sharp as a beacon's
  0.002 rad leaves a handful of particles with weight after one frame), and for a post's
  bearing the tail the robust sigma does not see (below);
- `post_side_swap`: the share of posts with a known side that fit the goal's other post;
- lines: per distance band of the segment's midpoint the robust sigma of rho and theta;
  rho^2 = line_rho_sigma^2 + (line_endpoint_ratio x distance)^2 and theta^2 =
  line_theta_sigma^2 + (line_theta_growth x distance)^2 by count-weighted least squares over
  the bands (the model's widening, `spqr.localization.percepts`).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from spqr.core.config import CONFIG_DIR, load_toml
from spqr.experiments.oracle_calibration import to_toml
from spqr.localization.field_map import field_map
from spqr.localization.percept_errors import PerceptErrors
from spqr.representations.game import GamePhase
from spqr.representations.modeling import GroundTruthPose
from spqr.representations.percepts import LandmarkPercept, LinePercept

MEASURED = CONFIG_DIR / "localization_measured.toml"
FITTED = CONFIG_DIR / "localization_fit.toml"
SEEDS = (43, 44)  # development seeds (docs/experiments.md), used for nothing else
SECONDS = 25.0
TEAMS = ("spqr", "spqr")
GATE = 250.0  # mm: the line model's gate (MclParams.line_gate) for the association
BANDS = (0.0, 500.0, 1000.0, 1500.0, 2000.0, 3000.0, 6000.0)  # mm, line midpoint distance
MIN_BAND = 30  # segments a band needs to enter the line fit
MIN_THETA = 0.01  # rad: the line theta sigma never below this
MIN_RHO = 20.0  # mm: nor the rho sigma (near bands measure 4-12 mm: sharper than 150 particles resolve)
# A goal post's bearing was heavy-tailed: a robot before the goal cut the goal blob, whose
# edge was then reported as a post (camera, development seeds 60-65: of the posts beyond 3 m
# 23 % off by > 0.03 rad, 12 % by > 0.06, robust sigma 0.015); on replays of those matches
# 0.08 rad took the mean position error from 82 to 64 mm (docs/localization.md, "Where the
# camera error came from"). The detector no longer reports such edges (2 % of those posts
# off by > 0.03 rad, "Goal posts of cut goal blobs"); 0.08 stays until measured closed loop.
FLOOR = {"beacon_bearing_sigma": 0.03, "beacon_distance_sigma": 0.08,
         "post_bearing_sigma": 0.08, "post_distance_sigma": 0.10}
COMMAND = "python -m spqr.experiments.localization_fit"
DIGITS = 4


def _round(x: float) -> float:
    return float(f"{x:.{DIGITS}g}")


def collect(seed: int, seconds: float = SECONDS, into: PerceptErrors | None = None
            ) -> PerceptErrors:
    """Every PLAYING frame of one camera match: each robot on the field, its percepts
    against its true pose."""
    from spqr.experiments.match import Match, MatchConfig
    from spqr.field import FIELD
    from spqr.sim import state as S

    errors = into or PerceptErrors()
    match = Match(MatchConfig(seed=seed, half_duration=seconds, halves=1, teams=TEAMS,
                              perception="camera"))
    while not match.referee.finished:
        flips = {t.color: t.defends_positive_x for t in match.referee.state.teams}
        match.step(record=False)
        if match.referee.state.phase is not GamePhase.PLAYING:
            continue
        for i, agent in enumerate(match.agents):
            bb = agent.blackboard
            truth = bb[GroundTruthPose]
            if (match.world.robots[i, S.POSTURE] == S.POSTURE_PENALIZED
                    or not FIELD.on_carpet(truth.x, truth.y)):
                continue
            errors.add(truth, bb[LandmarkPercept], bb[LinePercept],
                       field_map(flips[match.world.slots[i].team]), GATE)
    return errors


def robust_sigma(values: list[float] | np.ndarray) -> float:
    a = np.asarray(values, float)
    return float(1.4826 * np.median(np.abs(a - np.median(a)))) if len(a) else math.nan


def outlier_share(values: list[float]) -> float:
    a = np.asarray(values, float)
    if not len(a):
        return 0.0
    return float(np.mean(np.abs(a - np.median(a)) > 4.0 * robust_sigma(a)))


def measurement(e: PerceptErrors) -> dict[str, dict]:
    """The tables of configs/localization_measured.toml (without [run])."""
    def kind(values: list[float]) -> dict[str, float]:
        return {"robust_sigma": robust_sigma(values), "median": float(np.median(values)),
                "outlier_share": outlier_share(values), "count": len(values)}

    d, rho, theta = (np.array(v) for v in (e.line_distance, e.line_rho, e.line_theta))
    bands: dict[str, list] = {"distance": [], "rho_sigma": [], "theta_sigma": [], "count": []}
    for lo, hi in zip(BANDS[:-1], BANDS[1:], strict=True):
        sel = (d >= lo) & (d < hi)
        if sel.sum() >= MIN_BAND:
            bands["distance"].append(float(d[sel].mean()))
            bands["rho_sigma"].append(robust_sigma(rho[sel]))
            bands["theta_sigma"].append(robust_sigma(theta[sel]))
            bands["count"].append(int(sel.sum()))
    return {
        "beacon_bearing": kind(e.beacon_bearing), "beacon_log_distance": kind(e.beacon_log_distance),
        "post_bearing": kind(e.post_bearing), "post_log_distance": kind(e.post_log_distance),
        "post_side": {"sided": e.posts_sided, "swapped": e.posts_swapped},
        "lines": {"seen": e.lines_seen, "false": e.lines_false},
        "line_bands": bands,
    }


def fit(measured: dict) -> dict[str, float]:
    """The [params.monte_carlo] values (MclParams fields) a measurement gives."""
    out = {name: max(measured[kind]["robust_sigma"], FLOOR[name]) for name, kind in (
        ("beacon_bearing_sigma", "beacon_bearing"), ("beacon_distance_sigma", "beacon_log_distance"),
        ("post_bearing_sigma", "post_bearing"), ("post_distance_sigma", "post_log_distance"))}
    side = measured["post_side"]
    out["post_side_swap"] = side["swapped"] / side["sided"] if side["sided"] else 0.0
    rho0, ratio, theta0, growth = fit_lines(measured["line_bands"])
    out |= {"line_rho_sigma": rho0, "line_endpoint_ratio": ratio, "line_theta_sigma": theta0,
            "line_theta_growth": growth}
    return {k: _round(v) for k, v in out.items()}


def fit_lines(bands: dict[str, list]) -> tuple[float, float, float, float]:
    """(line_rho_sigma, line_endpoint_ratio, line_theta_sigma, line_theta_growth): each of
    rho's and theta's band variances as base^2 + (growth x distance)^2 (count-weighted
    least squares, both terms >= 0)."""
    d, n = (np.asarray(bands[k], float) for k in ("distance", "count"))
    rho = _growth(d, np.asarray(bands["rho_sigma"], float), n)
    theta = _growth(d, np.asarray(bands["theta_sigma"], float), n)
    return max(rho[0], MIN_RHO), rho[1], max(theta[0], MIN_THETA), theta[1]


def _growth(d: np.ndarray, sigma: np.ndarray, n: np.ndarray) -> tuple[float, float]:
    """(base, growth) with sigma^2 = base^2 + (growth d)^2 by weighted least squares."""
    w = np.sqrt(n)
    a = np.column_stack([np.ones_like(d), d**2]) * w[:, None]
    base, slope = np.linalg.lstsq(a, sigma**2 * w, rcond=None)[0]
    if slope <= 0.0:
        base, slope = float(np.average(sigma**2, weights=n)), 0.0
    elif base < 0.0:
        base, slope = 0.0, float(np.sum(n * sigma**2 * d**2) / np.sum(n * d**4))
    return math.sqrt(base), math.sqrt(slope)


def header(seeds: tuple[int, ...], seconds: float, what: str, note: str = "") -> str:
    notes = "".join(f"\n# {line}" for line in note.splitlines())
    return (f"# {what}\n# - generated by `{COMMAND}` (seeds {', '.join(map(str, seeds))}, "
            f"{seconds:g} s of PLAYING each: spqr v spqr,\n# camera perception, honest "
            f"defaults, every robot on the field against its true pose).{notes}\n# Do not "
            "edit; docs/localization.md#observation-sigmas-fitted-to-the-camera.")


def write_fit(measured: dict, path: Path = FITTED) -> dict[str, float]:
    seeds, seconds = tuple(measured["run"]["seeds"]), measured["run"]["seconds"]
    table = fit(measured)
    Path(path).write_text(to_toml({"params.monte_carlo": table}, header(
        seeds, seconds, "The observation models' sigmas, fitted to configs/localization_measured.toml")))
    return table


def measure_and_fit(seeds: tuple[int, ...] = SEEDS, seconds: float = SECONDS,
                    measured_path: Path = MEASURED, fitted: Path = FITTED) -> dict[str, float]:
    """Measure on the seeds, write the measurement and the fit from it (as written)."""
    errors = PerceptErrors()
    for seed in seeds:
        collect(seed, seconds, errors)
    write_measurement(errors, seeds, seconds, measured_path)
    return write_fit(load_toml(measured_path), fitted)


def write_measurement(errors: PerceptErrors, seeds: tuple[int, ...], seconds: float,
                      path: Path = MEASURED, note: str = "") -> None:
    measured = {"run": {"seeds": list(seeds), "seconds": seconds, "gate": GATE,
                        "bands": list(BANDS)}, **measurement(errors)}
    Path(path).write_text(to_toml(measured, header(
        seeds, seconds, "What camera perception's landmarks and lines are off by", note)))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog=COMMAND, description=__doc__.splitlines()[0])
    parser.add_argument("--refit", action="store_true",
                        help=f"only refit {FITTED.name} from {MEASURED.name}")
    args = parser.parse_args(argv)
    table = write_fit(load_toml(MEASURED)) if args.refit else measure_and_fit()
    for key, value in table.items():
        print(f"{key} = {value}")


if __name__ == "__main__":
    main()
