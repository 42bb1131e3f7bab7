"""Monte Carlo localization (Fox, Burgard, Dellaert, Thrun 1999) with sensor resetting.

One frame: predict with the odometry (`motion`), weigh by the percepts (`observation`),
re-seed part of the set from the percepts when they are poorly explained (`resetting`),
resample when the weights have degenerated (`resampling`), estimate (`estimate`).
Constructor takes the parameters and the random generator, methods take data.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from spqr.localization import observation, priors, resetting
from spqr.localization.estimate import PoseEstimate, best_cluster
from spqr.localization.field_map import FieldMap
from spqr.localization.motion import predict
from spqr.localization.params import MclParams
from spqr.localization.particles import ParticleSet
from spqr.localization.percepts import Observations
from spqr.localization.resampling import resample

RESAMPLE_BELOW = 0.5  # resample when the effective sample size falls below this fraction of N


@dataclass(frozen=True, slots=True)
class Correction:
    """What one weighing step saw: the mean per-observation likelihood, how many particles
    sensor resetting replaced."""

    quality: float
    replaced: int


class MonteCarloFilter:
    """A particle filter over (x, y, theta) in one team frame.

    `reference` weighs with the plain-numpy observation model instead of the compiled kernel
    (same numbers, for benchmarks and tests).
    """

    def __init__(self, params: MclParams, rng: np.random.Generator,
                 reference: bool = False) -> None:
        self.params = params
        self.rng = rng
        self.reference = reference
        self.particles = ParticleSet.from_poses(np.zeros((params.particles, 3)))
        self._model = np.array([params.line_gate, params.outlier, params.distance_outlier,
                                params.line_range_floor])
        self._likelihood = np.empty(params.particles)
        self.w_slow = self.w_fast = 0.0
        self.last_estimate: PoseEstimate | None = None

    def reset(self, poses: np.ndarray) -> None:
        """Start again from these (N, 3) poses, equally weighted, likelihood averages cleared."""
        self.particles = ParticleSet.from_poses(poses)
        self.w_slow = self.w_fast = 0.0
        self.last_estimate = None

    def predict(self, delta: tuple[float, float, float]) -> None:
        predict(self.particles, delta, self.params, self.rng)

    def likelihood(self, obs: Observations, field: FieldMap,
                   poses: ParticleSet | None = None) -> np.ndarray:
        """Per-particle likelihood of the observations (of `poses`, default the set)."""
        p = self.particles if poses is None else poses
        if self.reference:
            return observation.likelihoods_reference(p.x, p.y, p.theta, obs.marks, obs.lines,
                                                     field.lines, self._model)
        out = self._likelihood if len(p) == len(self._likelihood) else np.empty(len(p))
        observation.likelihoods(p.x, p.y, p.theta, obs.marks, obs.lines, field.lines,
                                self._model, out)
        return out

    def correct(self, obs: Observations, field: FieldMap) -> Correction:
        """Weigh by this frame's observations, reset from the percepts if they are poorly
        explained, resample if needed. No observations: nothing happens."""
        k = obs.count
        if k == 0:
            return Correction(1.0, 0)
        p, params = self.particles, self.params
        likely = self._weigh(obs, field, p)
        evidence = float(np.dot(p.weight, likely))
        quality = evidence ** (1.0 / k)
        if self.w_slow == 0.0:
            self.w_slow = self.w_fast = quality
        self.w_slow += params.alpha_slow * (quality - self.w_slow)
        self.w_fast += params.alpha_fast * (quality - self.w_fast)
        p.weight *= likely
        p.normalize()
        replaced = self._sensor_reset(obs, field, quality, evidence)
        if replaced or p.effective_size() < RESAMPLE_BELOW * len(p):
            resample(p, self.rng)
        return Correction(quality, replaced)

    def reset_fraction(self, quality: float) -> float:
        """The fraction of particles sensor resetting replaces at this likelihood: a fixed
        share below the threshold, and the augmented-MCL share when the fast average of the
        likelihood drops well below the slow one."""
        params = self.params
        fraction = params.reset_fraction if quality < params.reset_threshold else 0.0
        if self.w_slow > 0.0 and params.reset_ratio > 0.0:
            fraction = max(fraction, 1.0 - self.w_fast / (params.reset_ratio * self.w_slow))
        return min(fraction, params.max_reset_fraction)

    def _sensor_reset(self, obs: Observations, field: FieldMap, quality: float,
                      evidence: float) -> int:
        """Replace the lightest particles with samples from the percepts, or (no landmark to
        sample from, and lost) a smaller share with poses anywhere on the field.
        Unnormalised, a kept particle weighs prior weight x likelihood (= posterior x
        `evidence`), a new one `reset_weight` / N x its likelihood: below 1, one frame's
        percepts do not outweigh the whole history, a misread does not move the estimate,
        and a real kidnap still wins within a few frames, as every frame favours the new
        particles again."""
        p, params = self.particles, self.params
        fraction = self.reset_fraction(quality)
        anchors = obs.anchors if len(obs.anchors) or not self.lost else obs.fallback
        if len(anchors) == 0:  # poses from nowhere only once lost, not on one bad frame
            fraction *= params.random_fraction if self.lost else 0.0
        elif len(anchors) == 1 and not self.lost:  # a donut: a ring of poses, not a fix
            fraction *= params.donut_fraction
        n = int(round(fraction * len(p)))
        if n == 0:
            return 0
        if len(anchors):
            near = None
            if len(anchors) == 1 and params.donut_near > 0.0:  # a donut partly by the cloud
                near = self._beside_cloud(anchors[0], int(round(params.donut_near * n)))
            anchors = anchors.copy()
            anchors[:, 4:] *= params.reset_spread
            samples = resetting.sample_from_percepts(anchors, n, self.rng, params.reset_xy_sigma,
                                                     params.reset_theta_sigma,
                                                     (field.carpet_x, field.carpet_y), near)
        else:
            samples = priors.uniform(n, self.rng, field.half_length, field.half_width)
        fresh = ParticleSet.from_poses(samples)
        fresh_likely = self._weigh(obs, field, fresh)
        lightest = np.argsort(p.weight, kind="stable")[:n]
        p.replace(lightest, samples)
        p.weight *= evidence
        p.weight[lightest] = params.reset_weight * fresh_likely / len(p)
        p.normalize()
        return n

    def _beside_cloud(self, anchor: np.ndarray, m: int) -> np.ndarray:
        """(<= m, 2) points where a donut around `anchor` is to pass the cloud: m particles
        drawn by weight, of which those the landmark's ring misses by a little only
        (`resetting.near_misses`). A cloud at another distance, or seeing the landmark far
        from its bearing, may have been kidnapped: none, and (no particle of it near) nothing
        drawn, so the ring all around is what `donut_near` 0 would give."""
        p, params = self.particles, self.params
        near = resetting.near_misses(anchor, p.x, p.y, p.theta, params.near_distance_sigmas,
                                     params.near_bearing)
        if not near.any():
            return np.zeros((0, 2))
        pick = self.rng.choice(len(p), m, p=p.weight)
        pick = pick[near[pick]]
        return np.column_stack((p.x[pick], p.y[pick]))

    @property
    def lost(self) -> bool:
        """The percepts have been poorly explained for a while (the fast likelihood average
        is low): the estimate, however tight, is not to be trusted."""
        return self.w_slow > 0.0 and self.w_fast < self.params.lost_quality

    def estimate(self) -> PoseEstimate:
        """The best cluster's mean and covariance (sticking to the previous one's cluster
        while it keeps `cluster_keep` of the heaviest one's weight)."""
        self.last_estimate = best_cluster(self.particles, self.params.cluster_radius,
                                          self.last_estimate, self.params.cluster_keep)
        return self.last_estimate

    def _weigh(self, obs: Observations, field: FieldMap, p: ParticleSet) -> np.ndarray:
        """The likelihood of `p`, times a small factor for a particle off the carpet (one
        compiled pass; the buffer of `likelihood`)."""
        likely = self.likelihood(obs, field, p)
        observation.off_carpet(p.x, p.y, field.carpet_x, field.carpet_y, likely)
        return likely
