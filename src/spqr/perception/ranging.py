"""How far an object is, from the image: by its known height, by the ground under it, fused.

Every estimate is a horizontal distance (mm, on the ground plane) from the camera with its
1-sigma error: a height in the image is off by about a pixel at each edge, a ground
intersection by the camera matrix's pitch error (`angle_sigma`, the gait's sway the joint
angles do not see), which grows as the ray grazes the ground. Fusing them by inverse variance
lets the ground rule near and the size far away.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from spqr.perception.projection import Projection


@dataclass(frozen=True, slots=True)
class Estimate:
    distance: float  # mm, horizontal, from the camera
    sigma: float  # mm


def by_height(projection: Projection, u: float, v_top: float, v_bottom: float, z_top: float,
              z_bottom: float, pixel_sigma: float = 0.7) -> Estimate | None:
    """From the rows (pixel edges) where heights z_top > z_bottom (mm) of an upright object
    appear in column u; None when they are not apart."""
    distance = projection.range_between(u, v_top, v_bottom, z_top, z_bottom)
    if not math.isfinite(distance) or distance <= 0.0:
        return None
    pixels = max(v_bottom - v_top, 1e-6)
    return Estimate(distance, distance * math.sqrt(2.0) * pixel_sigma / pixels)


def by_ground(projection: Projection, u: float, v: float, z: float = 0.0,
              angle_sigma: float = 0.03) -> Estimate | None:
    """From where the ray through (u, v) meets the plane at height z; None when it does not
    go down to it."""
    drop = -projection.ray(u, v)[2]
    height = projection.height - z
    if drop <= 1e-3 or height <= 0.0:
        return None
    flat = math.sqrt(max(1.0 - drop * drop, 0.0))
    distance = height * flat / drop
    # d(distance)/d(depression angle) = distance / (sin cos) of the depression
    return Estimate(distance, distance * angle_sigma / max(drop * flat, 1e-6))


def fuse(estimates: list[Estimate | None]) -> Estimate | None:
    """The inverse-variance mean of the estimates there are (None when there are none)."""
    total, weighted = 0.0, 0.0
    for e in estimates:
        if e is not None:
            weight = 1.0 / max(e.sigma, 1e-6) ** 2
            total += weight
            weighted += weight * e.distance
    if total == 0.0:
        return None
    return Estimate(weighted / total, 1.0 / math.sqrt(total))
