"""What Monte Carlo localization is tuned by, bound from a team's `[params.monte_carlo]` table."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from spqr.core.config import CONFIG_DIR, bind, load_toml
from spqr.core.errors import ConfigError

FITTED = CONFIG_DIR / "localization_fit.toml"  # `python -m spqr.experiments.localization_fit`


def _fitted() -> dict[str, float]:
    """The observation models' sigmas fitted to camera perception (empty without the file)."""
    if not FITTED.exists():
        return {}
    table = load_toml(FITTED).get("params", {}).get("monte_carlo", {})
    return table if isinstance(table, dict) else {}


FIT = _fitted()


@dataclass(frozen=True, slots=True)
class MclParams:
    """Particle count, motion noise, observation sigmas and sensor-resetting thresholds.

    Lengths in mm, angles in rad. Distance sigmas are of log(measured / expected): a relative
    error, as the percepts' distance noise is (the seed's "sigma_linear * measuredDistance").
    """

    particles: int = 150
    seed: int = 0  # mixed with the match seed, team and number: each robot its own stream
    # motion model: odometry displacement as the proposal, noise proportional to it
    odometry_trans_ratio: float = 0.08  # translation sigma per mm moved
    # rotation sigma per rad turned: wide, as a turn started from standing is over-reported
    # (the body lags the walk engine, 0.52 s in MuJoCo; field players turn 0.73-0.86 of what
    # their odometry says, docs/localization.md)
    odometry_rot_ratio: float = 0.5
    # from standing the body lags the odometry's walk engine (s; 0: no lag; motion.StartLag):
    # the normal gait's (configs/motion_calibration.toml), and the goalkeeper's (player 1),
    # whose goalkeeper pose follows its walk engine at once (lag_forward = lag_turn = 0
    # there). With the normal gait's lag the keeper believed 0.3-0.4 rad less of each short turn
    # than it made: its heading was off by 0.32 rad (95th percentile) against 0.05 with its
    # own, and its pose invalid for 3.4 s (test_soccer_team's match, docs/plans.md)
    start_lag_forward: float = 0.12
    start_lag_turn: float = 0.52
    keeper_start_lag_forward: float = 0.0
    keeper_start_lag_turn: float = 0.0
    odometry_drift: float = 0.0005  # extra rotation sigma per mm moved (rad/mm)
    # constant sigma per frame (mm, rad): keeps the cloud from collapsing onto one pose and
    # follows what odometry never sees (pushes, a blocked walk: up to ~6 mm a frame)
    jitter_xy: float = 8.0
    jitter_theta: float = 0.004
    # observation models, fitted to camera perception (FITTED, docs/localization.md): the
    # percepts' robust sigmas, not sharper than the particles resolve
    beacon_bearing_sigma: float = FIT.get("beacon_bearing_sigma", 0.03)
    beacon_distance_sigma: float = FIT.get("beacon_distance_sigma", 0.08)
    post_bearing_sigma: float = FIT.get("post_bearing_sigma", 0.03)
    post_distance_sigma: float = FIT.get("post_distance_sigma", 0.10)  # 0: no distance term
    # share of posts of known side that are the goal's other post (0: the side is trusted)
    post_side_swap: float = FIT.get("post_side_swap", 0.0)
    line_theta_sigma: float = FIT.get("line_theta_sigma", 0.12)
    line_rho_sigma: float = FIT.get("line_rho_sigma", 120.0)
    # the sigmas grow with the segment's distance: rho by this x distance (mm / mm)...
    line_endpoint_ratio: float = FIT.get("line_endpoint_ratio", 0.05)
    line_theta_growth: float = FIT.get("line_theta_growth", 0.00007)  # ...theta (rad / mm)
    # rho errors grow with rho (a pitched camera scales the ground): the residual is relative
    # to the range above this (mm; 0: absolute; spqr.localization.observation)
    line_range_floor: float = 0.0
    line_gate: float = 250.0  # an observed line's midpoint must lie on a field line's extent +-
    outlier: float = 0.02  # likelihood floor of one observation (misreads, occlusions)
    distance_outlier: float = 0.3  # floor of a marker's distance term (misread distances)
    # sensor resetting (Lenser & Veloso 2000), driven by the per-observation likelihood
    reset_threshold: float = 0.12  # below this mean likelihood the cloud is re-seeded...
    reset_fraction: float = 0.3  # ...replacing this fraction of it with percept samples
    alpha_slow: float = 0.005  # averages of the likelihood (augmented MCL): the fast one
    alpha_fast: float = 0.3  # falling under reset_ratio x the slow one also re-seeds,
    reset_ratio: float = 0.5  # the share 1 - fast / (reset_ratio x slow); 0 turns it off
    max_reset_fraction: float = 0.5
    reset_weight: float = 0.1  # prior weight of a re-seeded particle, x 1/N (1: one frame decides)
    random_fraction: float = 0.0  # lost, no landmark seen: this share of it, uniform
    donut_fraction: float = 0.0  # one landmark, not lost: this share of it (a ring, no fix)
    donut_near: float = 0.0  # share of a donut's samples on the ring where the cloud is,
    # drawn from cloud points the ring misses by little: within this x the distance sigma...
    near_distance_sigmas: float = 3.0
    near_bearing: float = 0.35  # ...seeing the landmark this near its bearing (rad)
    lost_quality: float = 0.15  # fast likelihood average below this: RobotPose not valid
    reset_spread: float = 0.5  # samples redraw distances, bearings at this x the model sigmas
    reset_xy_sigma: float = 60.0  # and add this noise to triangulated / donut samples (mm)
    reset_theta_sigma: float = 0.08
    # priors: where the rules put the robot (team frame, on either side line, facing in)
    initial_depth: float = 2700.0  # before a half: x in [-initial_depth, 0]
    return_depth: float = 1500.0  # back from a penalty: x in [-return_depth, 0]
    # estimate
    cluster_radius: float = 400.0  # particles within this of the best one make the cluster
    cluster_keep: float = 0.5  # stay with the previous cluster while it has this x the best
    valid_deviation: float = 500.0  # RobotPose.valid needs a smaller 1-sigma spread (mm)
    cloud_size: int = 50  # particles published in ParticleCloud (at most `particles`)

    def __post_init__(self) -> None:
        where = "[params.monte_carlo]"
        if not 10 <= self.particles <= 100_000:
            raise ConfigError(f"{where} particles: expected 10..100000, got {self.particles}")
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and value < 0.0:
                raise ConfigError(f"{where} {f.name}: must be >= 0, got {value}")
        for name in ("beacon_bearing_sigma", "beacon_distance_sigma", "post_bearing_sigma",
                     "line_theta_sigma", "line_rho_sigma"):
            if getattr(self, name) <= 0.0:
                raise ConfigError(f"{where} {name}: must be > 0, got {getattr(self, name)}")
        for name in ("outlier", "distance_outlier", "reset_threshold", "reset_fraction",
                     "max_reset_fraction", "alpha_slow", "alpha_fast", "reset_ratio",
                     "reset_weight", "cluster_keep", "random_fraction", "donut_fraction",
                     "donut_near", "lost_quality"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ConfigError(f"{where} {name}: must be in [0, 1], got {getattr(self, name)}")
        if not 0.0 <= self.post_side_swap < 0.5:
            raise ConfigError(f"{where} post_side_swap: must be in [0, 0.5), got "
                              f"{self.post_side_swap}")
        if self.alpha_slow >= self.alpha_fast:
            raise ConfigError(f"{where} alpha_slow ({self.alpha_slow}) must be smaller than "
                              f"alpha_fast ({self.alpha_fast})")
        if not 0 <= self.cloud_size <= 1000:
            raise ConfigError(f"{where} cloud_size: expected 0..1000, got {self.cloud_size}")

    @classmethod
    def from_table(cls, table: dict[str, Any], where: str = "[params.monte_carlo]") -> MclParams:
        """From a TOML table: unknown keys and wrong types are `ConfigError`s."""
        return bind(cls, table, where)
