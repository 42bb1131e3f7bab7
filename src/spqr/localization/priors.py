"""Where the robot may be before it has seen anything: the whole field, or where the rules
put it (on a side line of the own half, facing into the field), in the team frame."""

from __future__ import annotations

import numpy as np


def uniform(n: int, rng: np.random.Generator, half_length: float, half_width: float) -> np.ndarray:
    """(n, 3) poses anywhere inside the lines, any heading."""
    return np.column_stack((rng.uniform(-half_length, half_length, n),
                            rng.uniform(-half_width, half_width, n),
                            rng.uniform(-np.pi, np.pi, n)))


def side_lines(n: int, rng: np.random.Generator, x_min: float, x_max: float, half_width: float,
               inset: float = 120.0, xy_sigma: float = 60.0, theta_sigma: float = 0.15) -> np.ndarray:
    """(n, 3) poses just inside either side line between x_min and x_max, facing into the
    field: where a robot stands before a half or when it returns from a penalty."""
    side = np.where(rng.random(n) < 0.5, 1.0, -1.0)
    x = rng.uniform(x_min, x_max, n)
    y = side * (half_width - inset) + xy_sigma * rng.standard_normal(n)
    theta = -side * np.pi / 2 + theta_sigma * rng.standard_normal(n)
    return np.column_stack((x, y, theta))
