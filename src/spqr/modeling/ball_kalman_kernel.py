"""The ball Kalman filter's arithmetic on its 4-vector and 4x4 covariance, compiled.

numpy spends ~1 µs of dispatch on each small product, and a predict and a fuse are a dozen
of them: ~40 µs per robot and frame, more than the rest of the ball model. These kernels do
the same algebra in place, with the 2x2 inverse written out. The filter's logic (gating
decisions, restarts, ages) stays in `spqr.modeling.ball_kalman`.
State order (x, y, vx, vy), mm and mm/s.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def roll(mean: np.ndarray, cov: np.ndarray, dt: float, deceleration: float,
         accel_variance: float) -> None:
    """Predict dt s ahead in place: the ball rolls under constant deceleration until it
    stops; the covariance goes through the roll's Jacobian F and gains the white
    acceleration noise q g g^T, g = (dt^2 / 2, dt), on (x, vx) and on (y, vy)."""
    vx, vy = mean[2], mean[3]
    speed = math.hypot(vx, vy)
    if speed > 1e-6:
        t = min(dt, speed / deceleration)
        travelled = speed * t - 0.5 * deceleration * t * t
        shrink = max(speed - deceleration * dt, 0.0) / speed
        mean[0] += vx / speed * travelled
        mean[1] += vy / speed * travelled
        mean[2] = vx * shrink
        mean[3] = vy * shrink
        carry = travelled / speed  # d position / d velocity along the roll
    else:
        shrink, carry = 1.0, dt
    # F P F^T, F = [[I, carry I], [0, shrink I]]: rows first, then columns
    for col in range(4):
        cov[0, col] += carry * cov[2, col]
        cov[1, col] += carry * cov[3, col]
        cov[2, col] *= shrink
        cov[3, col] *= shrink
    for row in range(4):
        cov[row, 0] += carry * cov[row, 2]
        cov[row, 1] += carry * cov[row, 3]
        cov[row, 2] *= shrink
        cov[row, 3] *= shrink
    g0, g1 = 0.5 * dt * dt, dt
    pp, pv, vv = accel_variance * g0 * g0, accel_variance * g0 * g1, accel_variance * g1 * g1
    for axis in range(2):
        cov[axis, axis] += pp
        cov[axis, axis + 2] += pv
        cov[axis + 2, axis] += pv
        cov[axis + 2, axis + 2] += vv


@njit(cache=True)
def fuse(mean: np.ndarray, cov: np.ndarray, z: np.ndarray, r: np.ndarray, gate: float,
         max_speed: float) -> float:
    """The percept z (covariance r)'s squared Mahalanobis distance to the predicted
    position; when it is within `gate`, z is fused in place (gain K = P H^T S^-1, the
    covariance (I - K H) P made symmetric, the speed capped at `max_speed`)."""
    s00, s01 = cov[0, 0] + r[0, 0], cov[0, 1] + r[0, 1]
    s10, s11 = cov[1, 0] + r[1, 0], cov[1, 1] + r[1, 1]
    det = s00 * s11 - s01 * s10
    i00, i01, i10, i11 = s11 / det, -s01 / det, -s10 / det, s00 / det
    e0, e1 = z[0] - mean[0], z[1] - mean[1]
    d2 = e0 * (i00 * e0 + i01 * e1) + e1 * (i10 * e0 + i11 * e1)
    if d2 > gate:
        return d2
    gain = np.empty((4, 2))
    for row in range(4):
        gain[row, 0] = cov[row, 0] * i00 + cov[row, 1] * i10
        gain[row, 1] = cov[row, 0] * i01 + cov[row, 1] * i11
    for row in range(4):
        mean[row] += gain[row, 0] * e0 + gain[row, 1] * e1
    top = cov[:2, :].copy()  # H P: the covariance rows of the position
    for row in range(4):
        for col in range(4):
            cov[row, col] -= gain[row, 0] * top[0, col] + gain[row, 1] * top[1, col]
    for row in range(4):
        for col in range(row + 1, 4):
            cov[row, col] = cov[col, row] = 0.5 * (cov[row, col] + cov[col, row])
    speed = math.hypot(mean[2], mean[3])
    if speed > max_speed:
        mean[2] *= max_speed / speed
        mean[3] *= max_speed / speed
    return d2
