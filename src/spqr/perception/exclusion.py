"""Where field-line points must not come from: robots and beacons, whose white is no line.

An ERS-7's body, head and legs are white, and a beacon stands on a white base; a leg seen
against the carpet is a thin white stretch with green on both sides, just as a line. Three
masks keep them out: the image box of every robot found by its jersey and of every beacon
(a block of the object's size around its ground position), and, for robots whose jersey is
not in view, every white blob that rises above the horizon (nothing on the ground does; a
robot's head, 250 mm up, always does) is taken for a robot standing where the blob ends
lowest, and masked by that robot's box. A line behind a robot is lost in its box, never a
leg taken for a line.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from spqr.field.camera import horizon_v
from spqr.field.model import Color
from spqr.perception.projection import Projection
from spqr.perception.ranging import by_ground
from spqr.representations.perception import Blobs

ROBOT_HALF = 170.0  # mm: half the side of the square a robot stands in, any heading
ROBOT_HEIGHT = 270.0  # mm: the head's top, standing
FOOT_TO_CENTRE = 90.0  # mm from the nearest foot to the body centre

Box = tuple[int, int, int, int]
"""Image window u0, v0, u1, v1 (exclusive ends), clipped to the image."""


def object_box(projection: Projection, x: float, y: float, half: float, height: float
               ) -> Box | None:
    """The image window of the block [x +- half] x [y +- half] x [0, height] (robot frame,
    mm), or None when it is not in front of the camera."""
    k = projection.intrinsics
    ok, u0, v0, u1, v1 = _box(projection.camera, k.cu, k.cv, k.fu, k.fv, k.width, k.height,
                              x, y, half, height)
    return (u0, v0, u1, v1) if ok else None


@numba.njit(cache=True, nogil=True)
def _box(camera, cu, cv, fu, fv, width, height, x, y, half, top):
    """(ok, u0, v0, u1, v1): the block's corners through the camera, clipped to the image."""
    lo_u, hi_u, lo_v, hi_v = math.inf, -math.inf, math.inf, -math.inf
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            for z in (0.0, top):
                rx, ry = x + sx * half - camera[0, 3], y + sy * half - camera[1, 3]
                rz = z - camera[2, 3]
                depth = rx * camera[0, 0] + ry * camera[1, 0] + rz * camera[2, 0]
                if depth <= 1e-9:
                    return False, 0, 0, 0, 0
                side = rx * camera[0, 1] + ry * camera[1, 1] + rz * camera[2, 1]
                up = rx * camera[0, 2] + ry * camera[1, 2] + rz * camera[2, 2]
                u, v = cu - fu * side / depth, cv - fv * up / depth
                lo_u, hi_u, lo_v, hi_v = min(lo_u, u), max(hi_u, u), min(lo_v, v), max(hi_v, v)
    u0, u1 = int(max(0, math.floor(lo_u))), int(min(width, math.ceil(hi_u) + 1))
    v0, v1 = int(max(0, math.floor(lo_v))), int(min(height, math.ceil(hi_v) + 1))
    return u0 < u1 and v0 < v1, u0, v0, u1, v1


@numba.njit(cache=True, nogil=True)
def _feet(u_min, u_max, v_min, first, count, run_v, run_start, run_end, edges, image_height,
          min_rise):
    """(centre u, foot v) of each white region that rises `min_rise` px above the horizon
    (`edges`: its row at every column edge), as `rising_white` says; NaN for the others."""
    out = np.full((u_min.shape[0], 2), np.nan)
    for k in range(u_min.shape[0]):
        horizon = max(edges[u_min[k]], edges[u_max[k] + 1])
        if v_min[k] >= min(horizon, image_height) - min_rise:
            continue
        a0, a1 = 1 << 30, -1  # the columns of its pixels above the horizon
        for i in range(first[k], first[k] + count[k]):
            for u in range(run_start[i], run_end[i]):
                if run_v[i] < 0.5 * (edges[u] + edges[u + 1]) - min_rise:
                    a0, a1 = min(a0, u), max(a1, u + 1)
        if a1 < 0:
            continue
        reach = a1 - a0
        foot = -1
        for i in range(first[k], first[k] + count[k]):
            if run_start[i] < a1 + reach and run_end[i] > a0 - reach:
                foot = max(foot, run_v[i])
        out[k, 0], out[k, 1] = 0.5 * (a0 + a1), foot + 1.0
    return out


def rising_white(blobs: Blobs, projection: Projection, min_rise: int = 2,
                 half: float = ROBOT_HALF, height: float = ROBOT_HEIGHT) -> list[Box]:
    """Robot windows from the white blobs that reach at least `min_rise` px above the
    horizon: the robot stands where the blob ends lowest below its part above the horizon
    (in those columns widened by their width each side: the legs reach beyond the head)."""
    intr = projection.intrinsics
    white = blobs.of_color(Color.WHITE)
    if not len(white):
        return []
    # the horizon's row at every column edge (it is straight in the image)
    edges = horizon_v(np.arange(intr.width + 1, dtype=float), projection.camera, intr)
    r, runs = blobs.regions[white], blobs.runs  # the kernel reads their fields in place
    feet = _feet(r["u_min"], r["u_max"], r["v_min"], r["first_run"], r["run_count"],
                 runs["v"], runs["u_start"], runs["u_end"],
                 np.ascontiguousarray(edges, dtype=np.float64), float(intr.height),
                 float(min_rise))
    boxes = []
    for centre, foot in feet[~np.isnan(feet[:, 0])].tolist():
        reach = by_ground(projection, centre, foot)
        if reach is None:
            continue
        x, y = projection.along_ray(centre, foot, reach.distance + FOOT_TO_CENTRE)
        boxes.append(object_box(projection, x, y, half, height))
    return [b for b in boxes if b is not None]


def allowed_mask(shape: tuple[int, int], boxes: list[Box | None]) -> np.ndarray:
    """H x W bool: True outside every box."""
    allowed = np.ones(shape, dtype=bool)
    for box in boxes:
        if box is not None:
            u0, v0, u1, v1 = box
            allowed[v0:v1, u0:u1] = False
    return allowed
