"""The compiled Kalman algebra is the textbook matrix form: F P F^T + Q for the roll, and
K = P H^T S^-1, (I - K H) P for a fused percept, on random states."""

import math

import numpy as np
import pytest

from spqr.modeling.ball_kalman_kernel import fuse, roll

DECEL, Q, GATE, MAX_SPEED = 450.0, 400.0 ** 2, 13.8, 3000.0


def random_state(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    a = rng.normal(size=(4, 4)) * np.array([300.0, 300.0, 500.0, 500.0])
    return rng.normal(0.0, [2000.0, 1500.0, 800.0, 800.0]), a @ a.T + np.eye(4)


def rolled_by_matrices(mean: np.ndarray, cov: np.ndarray, dt: float
                       ) -> tuple[np.ndarray, np.ndarray]:
    speed = math.hypot(mean[2], mean[3])
    t = min(dt, speed / DECEL)
    travelled = speed * t - 0.5 * DECEL * t * t
    shrink, carry = max(speed - DECEL * dt, 0.0) / speed, travelled / speed
    f = np.array([[1, 0, carry, 0], [0, 1, 0, carry], [0, 0, shrink, 0], [0, 0, 0, shrink]])
    g = np.array([0.5 * dt * dt, dt])
    q = np.zeros((4, 4))
    for axis in range(2):
        idx = [axis, axis + 2]
        q[np.ix_(idx, idx)] = Q * np.outer(g, g)
    unit = mean[2:] / speed
    return (np.concatenate([mean[:2] + unit * travelled, mean[2:] * shrink]),
            f @ cov @ f.T + q)


@pytest.mark.parametrize("dt", [1 / 30, 0.2, 5.0])  # a frame, a gap, long enough to stop
def test_the_roll_is_the_jacobian_product_plus_white_acceleration(dt):
    rng = np.random.default_rng(11)
    for _ in range(20):
        mean, cov = random_state(rng)
        want_mean, want_cov = rolled_by_matrices(mean, cov, dt)
        roll(mean, cov, dt, DECEL, Q)
        np.testing.assert_allclose(mean, want_mean, rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(cov, want_cov, rtol=1e-10, atol=1e-6)


def test_a_fused_percept_takes_the_gain_of_the_innovation_covariance():
    rng = np.random.default_rng(12)
    h = np.eye(2, 4)
    gated = 0
    for k in range(50):
        mean, cov = random_state(rng)
        r = np.diag(rng.uniform(30.0, 300.0, 2) ** 2)
        s = h @ cov @ h.T + r
        far = 6.0 if k % 4 == 0 else 1.0  # every 4th a false ball, far out of the gate
        z = mean[:2] + far * rng.multivariate_normal(np.zeros(2), s)
        innovation = z - mean[:2]
        d2 = innovation @ np.linalg.solve(s, innovation)
        gain = cov @ h.T @ np.linalg.inv(s)
        want_mean, want_cov = mean + gain @ innovation, (np.eye(4) - gain @ h) @ cov
        speed = math.hypot(*want_mean[2:])
        if speed > MAX_SPEED:
            want_mean[2:] *= MAX_SPEED / speed
        before = mean.copy()
        got = fuse(mean, cov, z, r, GATE, MAX_SPEED)
        assert got == pytest.approx(d2, rel=1e-9)
        if d2 > GATE:  # gated out: the state is left as it was
            np.testing.assert_array_equal(mean, before)
            gated += 1
            continue
        np.testing.assert_allclose(mean, want_mean, rtol=1e-9, atol=1e-6)
        np.testing.assert_allclose(cov, 0.5 * (want_cov + want_cov.T), rtol=1e-7, atol=1e-4)
        np.testing.assert_array_equal(cov, cov.T)
    assert 8 <= gated <= 16
