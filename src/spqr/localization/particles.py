"""The particle set: poses (x, y, theta) in the team frame and their normalised weights."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit


@dataclass(slots=True)
class ParticleSet:
    """N pose hypotheses as parallel arrays (mm, mm, rad in (-pi, pi]) with weights summing to 1."""

    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    weight: np.ndarray

    @classmethod
    def from_poses(cls, poses: np.ndarray) -> ParticleSet:
        """Equally weighted particles from an (N, 3) array of poses."""
        poses = np.asarray(poses, dtype=np.float64)
        n = len(poses)
        return cls(poses[:, 0].copy(), poses[:, 1].copy(), wrap(poses[:, 2]),
                   np.full(n, 1.0 / n))

    def __len__(self) -> int:
        return len(self.x)

    def poses(self) -> np.ndarray:
        """(N, 3) copy of the poses."""
        return np.column_stack((self.x, self.y, self.theta))

    def replace(self, index: np.ndarray, poses: np.ndarray) -> None:
        """Overwrite the particles at `index` with `poses` (their weights are left as they are)."""
        self.x[index], self.y[index] = poses[:, 0], poses[:, 1]
        self.theta[index] = wrap(poses[:, 2])

    def normalize(self) -> None:
        """Weights to sum 1; all equal when they vanished (no particle explains the percepts)."""
        total = self.weight.sum()
        if total > 0.0 and np.isfinite(total):
            self.weight /= total
        else:
            self.weight[:] = 1.0 / len(self.weight)

    def effective_size(self) -> float:
        """1 / sum(w^2): N for equal weights, 1 when one particle holds all the weight."""
        return float(1.0 / np.dot(self.weight, self.weight))


def wrap(angle: np.ndarray) -> np.ndarray:
    """Angles to (-pi, pi]."""
    return np.pi - np.mod(np.pi - angle, 2.0 * np.pi)


@njit(cache=True)
def rounded_poses(x: np.ndarray, y: np.ndarray, theta: np.ndarray,
                  pick: np.ndarray) -> np.ndarray:
    """(k, 3) poses of the particles at `pick`, each value rounded to 3 decimals as
    `np.round` does it (times 1000, to the nearest integer, half to even, divided by 1000):
    one compiled pass instead of the three gathers, the stack and the rounding in numpy."""
    out = np.empty((pick.shape[0], 3))
    for r in range(pick.shape[0]):
        i = pick[r]
        out[r, 0] = np.rint(x[i] * 1000.0) / 1000.0
        out[r, 1] = np.rint(y[i] * 1000.0) / 1000.0
        out[r, 2] = np.rint(theta[i] * 1000.0) / 1000.0
    return out
