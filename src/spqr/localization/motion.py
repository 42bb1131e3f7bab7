"""The motion model: the odometry displacement is the proposal, its noise proportional to it."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.localization.params import MclParams
from spqr.localization.particles import ParticleSet
from spqr.representations.motion import OdometryData


def odometry_delta(before: OdometryData, after: OdometryData) -> tuple[float, float, float]:
    """The displacement between two accumulated odometry poses, in the robot frame at `before`
    (mm, mm, rad)."""
    c, s = math.cos(before.theta), math.sin(before.theta)
    dx, dy = after.x - before.x, after.y - before.y
    dth = math.atan2(math.sin(after.theta - before.theta), math.cos(after.theta - before.theta))
    return c * dx + s * dy, -s * dx + c * dy, dth


class StartLag:
    """The body's walk behind the odometry's: odometry counts the walk engine's velocity, and
    from standing the body follows it with a first-order lag per axis (MuJoCo: the first
    steps lose ground; configs/motion_calibration.toml, normal gait: 0.12 s forward, 0.52 s
    turning) until every axis has 90 % of it; walking, it follows at once. `body` turns an
    odometry displacement into the one the body is believed to have made."""

    def __init__(self, forward: float, turn: float) -> None:
        self.lags = (forward, 0.0, turn)
        self.velocity = [0.0, 0.0, 0.0]  # believed body velocity, mm/s, mm/s, rad/s
        self.starting = True

    def body(self, delta: tuple[float, float, float], dt: float) -> tuple[float, float, float]:
        if dt <= 0.0 or not any(self.lags):
            return delta
        v, target = self.velocity, [d / dt for d in delta]
        if abs(v[0]) + abs(v[1]) <= 1.0 and abs(v[2]) <= 0.01:
            self.starting = True
        if not self.starting:
            self.velocity = target
            return delta
        for k, lag in enumerate(self.lags):
            v[k] += (target[k] - v[k]) * (1.0 if lag <= 0.0 else -math.expm1(-dt / lag))
        if any(target) and all(abs(t) < 1e-6 or u * t >= 0.9 * t * t for u, t in zip(v, target, strict=True)):
            self.starting = False
        return v[0] * dt, v[1] * dt, v[2] * dt


def predict(particles: ParticleSet, delta: tuple[float, float, float], params: MclParams,
            rng: np.random.Generator) -> None:
    """Move every particle by the robot-frame displacement `delta` plus independent noise:
    sigma = ratio * |displacement| + a small constant jitter, per axis."""
    dx, dy, dth = delta
    moved = math.hypot(dx, dy)
    n = len(particles)
    noise = rng.standard_normal((3, n))
    sxy = params.odometry_trans_ratio * moved + params.jitter_xy
    sth = (params.odometry_rot_ratio * abs(dth) + params.odometry_drift * moved
           + params.jitter_theta)
    _move(particles.x, particles.y, particles.theta, dx, dy, dth, sxy, sth, noise)


@njit(cache=True)
def _move(x: np.ndarray, y: np.ndarray, theta: np.ndarray, dx: float, dy: float, dth: float,
          sxy: float, sth: float, noise: np.ndarray) -> None:
    """In place: each particle walks (dx, dy) + noise in its own frame, then turns."""
    for i in range(x.shape[0]):
        lx, ly = dx + sxy * noise[0, i], dy + sxy * noise[1, i]
        c, s = math.cos(theta[i]), math.sin(theta[i])
        x[i] += c * lx - s * ly
        y[i] += s * lx + c * ly
        a = theta[i] + dth + sth * noise[2, i]
        theta[i] = math.pi - (math.pi - a) % (2.0 * math.pi)
