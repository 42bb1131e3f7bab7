"""Foot loci: where a paw is, relative to its neutral point, at a given phase of its step.

rUNSWift-style: during stance the paw slides backward under the body at the walk speed;
during swing it returns forward along a half ellipse or a rectangle (lift, carry, lower).
Horizontal offsets are fractions of the step vector (-0.5 .. +0.5), lift a fraction of the
step height (0 .. 1), so the walk engine scales them per leg.
"""

from __future__ import annotations

import numpy as np


def smoothstep(u: np.ndarray | float) -> np.ndarray:
    """C1 ramp 0 → 1 on [0, 1]: zero velocity at both ends, so paws touch down gently."""
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


def swing_ellipse(s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Half ellipse: (forward fraction, lift fraction) at swing progress s in [0, 1]."""
    return -0.5 * np.cos(np.pi * s), np.sin(np.pi * s)


def trapezoid(s: np.ndarray, ramp: float) -> np.ndarray:
    """Position 0 → 1 on [0, 1] with a trapezoidal speed: accelerate over `ramp`, cruise,
    decelerate over the last `ramp`. Peak speed is only 1/(1 - ramp) of the mean, which keeps
    the swing within the servos' speed limits at high walk speeds."""
    r = min(max(ramp, 1e-3), 0.5)
    s = np.clip(s, 0.0, 1.0)
    peak = 1.0 / (1.0 - r)
    head = 0.5 * peak * s * s / r
    tail = 1.0 - 0.5 * peak * (1.0 - s) ** 2 / r
    cruise = peak * (s - r / 2)
    return np.where(s < r, head, np.where(s > 1.0 - r, tail, cruise))


def swing_rectangle(s: np.ndarray, lift_fraction: float) -> tuple[np.ndarray, np.ndarray]:
    """Rounded rectangle: lift over the first `lift_fraction` of the swing, lower over the
    last one; the carry forward spans the whole swing with a trapezoidal speed profile, so the
    paw clears the carpet without standing still in the air."""
    a = min(max(lift_fraction, 1e-3), 0.5)
    lift = np.minimum(smoothstep(s / a), smoothstep((1.0 - s) / a))
    return trapezoid(s, a) - 0.5, lift


def locus(phase: np.ndarray, duty: float, shape: str, lift_fraction: float
          ) -> tuple[np.ndarray, np.ndarray]:
    """(forward fraction, lift fraction) of the step at leg phase in [0, 1).

    Stance is phase < duty: the paw moves linearly from +0.5 to -0.5 of the step.
    """
    phase = np.asarray(phase, dtype=float) % 1.0
    stance = phase < duty
    s_stance = phase / duty
    s_swing = (phase - duty) / (1.0 - duty)
    if shape == "ellipse":
        fwd_swing, lift_swing = swing_ellipse(s_swing)
    else:
        fwd_swing, lift_swing = swing_rectangle(s_swing, lift_fraction)
    forward = np.where(stance, 0.5 - s_stance, fwd_swing)
    lift = np.where(stance, 0.0, lift_swing)
    return forward, lift
