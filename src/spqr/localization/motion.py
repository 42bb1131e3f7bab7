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
