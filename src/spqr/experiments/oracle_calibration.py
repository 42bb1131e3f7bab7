"""The oracle's default rates, fitted to what the camera pipeline measures
(`oracle_measure`): `configs/oracle_measured.toml` holds the measurement, and
`configs/oracle_calibration.toml` the [oracle] table fitted from it, which `OracleConfig()`
loads as its defaults. Regenerate both with `spqr oracle calibrate` (SEEDS, SECONDS);
`fit` alone turns a measurement file into the table (`spqr oracle calibrate --refit`).

Per kind, from its measurement:
- distance_ratio, bearing_sigma: the robust sigma (1.4826 x MAD) of the log distance ratio
  and of the bearing error, camera against the exact oracle with the same sway;
- outlier_share, outlier_distance_ratio, outlier_bearing_sigma: the share of errors beyond
  4 robust sigmas (the two axes' shares averaged) and their RMS;
- correlation_time: -LAG frames / ln(rho), rho the errors' correlation LAG frames apart
  (0 when rho <= 0: the residual does not persist);
- burst_fraction, burst_length: the share of visible frames in runs of >= BURST_MIN misses,
  and those runs' mean length;
- miss_near, miss_far: the line through the single-miss rates of the distance bands
  (weighted by frames), clipped to [0, 1];
and the confusion rates as counts over their denominators (docs/oracle.md).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from spqr.core.config import CONFIG_DIR, load_toml, toml_value
from spqr.experiments.oracle_measure import BANDS, BURST_MIN, LAG, Measurement, measure
from spqr.experiments.schedule import FRAMES_PER_SECOND
from spqr.sim.oracle_config import KINDS, OracleConfig

MEASURED = CONFIG_DIR / "oracle_measured.toml"
CALIBRATION = CONFIG_DIR / "oracle_calibration.toml"
SEEDS = (61, 62)  # development seeds (docs/experiments.md), used for nothing else
SECONDS = 40.0  # one half of PLAYING per seed
COMMAND = "spqr oracle calibrate"
RATES = {  # scalar rate: (count, denominator) in the measurement's [counts]
    "ball_false_positive_rate": ("ghost_balls", "frames_without_ball"),
    "red_as_ball": ("red_as_ball", "red_robots_seen_without_ball"),
    "robot_as_line": ("robot_as_line", "robots_seen_in_line_range"),
    "beacon_as_goal": ("beacon_as_goal", "beacons_seen"),
}
DIGITS = 4  # significant digits written


def _round(x: float) -> float:
    return float(f"{x:.{DIGITS}g}")


def miss_line(visible: list[int], detected: list[int]) -> tuple[float, float]:
    """(miss at 0, miss at max_range): weighted least squares through the bands' rates."""
    n, hit = np.array(visible, float), np.array(detected, float)
    used = n > 0
    if used.sum() < 2:
        rate = 1.0 - hit.sum() / max(n.sum(), 1.0)
        return rate, rate
    r = (np.arange(BANDS) + 0.5) / BANDS
    a = np.column_stack([1.0 - r, r])[used] * np.sqrt(n[used])[:, None]
    b = (1.0 - hit[used] / n[used]) * np.sqrt(n[used])
    near, far = np.linalg.lstsq(a, b, rcond=None)[0]
    return float(np.clip(near, 0.0, 1.0)), float(np.clip(far, 0.0, 1.0))


def fit_kind(m: dict) -> dict[str, float]:
    """One kind's PerceptNoise fields from its measurement table."""
    near, far = miss_line(m["visible"], m["detected"])
    rho = m["lag_correlation"]
    tau = -(LAG / FRAMES_PER_SECOND) / math.log(rho) if 0.0 < rho < 1.0 else 0.0
    frames = sum(m["visible"]) + m["burst_frames"]
    bursts = m["bursts"] > 0 and frames > 0
    return {k: _round(v) for k, v in {
        "distance_ratio": m["distance_sigma"], "bearing_sigma": m["bearing_sigma"],
        "miss_near": near, "miss_far": far, "correlation_time": tau,
        "burst_fraction": m["burst_frames"] / frames if bursts else 0.0,
        "burst_length": m["burst_frames"] / m["bursts"] / FRAMES_PER_SECOND if bursts else 0.25,
        "outlier_share": 0.5 * (m["distance_outlier_share"] + m["bearing_outlier_share"]),
        "outlier_distance_ratio": m["distance_outlier_rms"],
        "outlier_bearing_sigma": m["bearing_outlier_rms"]}.items()}


def fit(measured: dict) -> dict:
    """The [oracle] table (OracleConfig.from_table keys) a measurement gives."""
    counts = measured["counts"]
    table: dict = {"partial_power": 0.0}
    for name, (count, total) in RATES.items():
        table[name] = _round(counts[count] / counts[total]) if counts[total] else 0.0
    for kind in KINDS:
        table[kind] = fit_kind(measured[kind])
    return table


def _value(v: object) -> str:
    return toml_value(v, _round)


def to_toml(tables: dict[str, dict], header: str) -> str:
    """Tables of scalars and lists as TOML text; scalars of the top level first."""
    lines = [header, ""]
    for name, table in tables.items():
        scalars = {k: v for k, v in table.items() if not isinstance(v, dict)}
        lines += [f"[{name}]", *(f"{k} = {_value(v)}" for k, v in scalars.items()), ""]
        for sub, inner in table.items():
            if isinstance(inner, dict):
                lines += [f"[{name}.{sub}]", *(f"{k} = {_value(v)}" for k, v in inner.items()),
                          ""]
    return "\n".join(lines)


def header(seeds: tuple[int, ...], seconds: float, what: str) -> str:
    return (f"# {what}\n# - generated by `{COMMAND}` (seeds {', '.join(map(str, seeds))}, "
            f"{seconds:g} s of PLAYING each: spqr v baseline,\n# honest defaults, the red "
            "robots' camera pipeline against the exact oracle with the same\n# sway). Do not "
            "edit; docs/oracle.md#where-the-rates-come-from.")


def write_calibration(measured: dict, path: Path = CALIBRATION) -> dict:
    seeds, seconds = tuple(measured["run"]["seeds"]), measured["run"]["seconds"]
    table = fit(measured)
    Path(path).write_text(to_toml({"oracle": table}, header(
        seeds, seconds, "The oracle's default rates, fitted to configs/oracle_measured.toml")))
    return table


def calibrate(seeds: tuple[int, ...] = SEEDS, seconds: float = SECONDS,
              measured_path: Path = MEASURED, calibration: Path = CALIBRATION) -> dict:
    """Measure on the seeds, write the measurement and the calibration fitted from it;
    returns the fitted [oracle] table."""
    total = Measurement(OracleConfig())
    for seed in seeds:
        measure(seed, seconds, into=total)
    measured = {"run": {"seeds": list(seeds), "seconds": seconds, "bands": BANDS,
                        "burst_min": BURST_MIN, "lag": LAG}, **total.table()}
    Path(measured_path).write_text(to_toml(measured, header(
        seeds, seconds, "What the camera pipeline perceives against the exact oracle")))
    return write_calibration(load_toml(measured_path), calibration)  # fitted as written


def refit(measured_path: Path = MEASURED, calibration: Path = CALIBRATION) -> dict:
    return write_calibration(load_toml(measured_path), calibration)
