"""The motion model: the odometry displacement is the proposal, its noise proportional to it."""

from __future__ import annotations

import math

import numpy as np

from spqr.localization.params import MclParams
from spqr.localization.particles import ParticleSet, wrap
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
    lx, ly = dx + sxy * noise[0], dy + sxy * noise[1]
    c, s = np.cos(particles.theta), np.sin(particles.theta)
    particles.x += c * lx - s * ly
    particles.y += s * lx + c * ly
    particles.theta = wrap(particles.theta + dth + sth * noise[2])
