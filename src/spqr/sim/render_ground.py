"""Ray casting of the ground: carpet, white lines, grey floor, and the hall's walls beyond.

Every pixel's ray (global frame, scaled to unit camera depth, so the ray parameter is the
hit's depth along the optical axis in mm) meets the plane z = 0 or, above the horizon, the
walls of the hall at the floor's edge. Scene layout: `render_scene`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from spqr.sim.render_scene import (
    AMBIENT,
    CIRCLE_BIT,
    FAR,
    G_CARPET_X,
    G_CARPET_Y,
    G_CELL,
    G_CIRCLE_R,
    G_FLOOR_X,
    G_FLOOR_Y,
    G_LINE_HALF,
    G_LINES,
    G_MARGIN,
    LIGHT_DIR,
    M_BACKGROUND,
    M_CARPET,
    M_FLOOR,
    M_LINE,
    OBJ_BACKGROUND,
    OBJ_CARPET,
    OBJ_FLOOR,
    OBJ_LINE,
)

ALL_LINES = np.int64(-1)  # a line mask with every bit set


@njit(cache=True, inline='always')
def hall_hit(ox, oy, oz, dx, dy, dz, ground, hall) -> tuple[float, float, float]:
    """Where a ray meets the walls of the hall (at the floor's edge), and their brightness
    there: the pattern along the perimeter, darker higher up."""
    wx, wy = ground[G_FLOOR_X], ground[G_FLOOR_Y]
    tx = ((wx if dx > 0.0 else -wx) - ox) / dx if abs(dx) > 1e-12 else FAR
    ty = ((wy if dy > 0.0 else -wy) - oy) / dy if abs(dy) > 1e-12 else FAR
    t = min(tx, ty)
    x, y = ox + t * dx, oy + t * dy
    if tx < ty:  # an end wall (x = +-wx), else a side wall (y = +-wy)
        s = wy + y if dx > 0.0 else 4.0 * wy + 2.0 * wx - (wy + y)
    else:
        s = 2.0 * wy + (wx - x) if dy > 0.0 else 4.0 * wy + 2.0 * wx + (wx + x)
    n = hall.shape[0]
    k = min(n - 1, max(0, int(s / (4.0 * (wx + wy)) * n)))
    return x, y, hall[k] * max(0.35, 1.0 - (oz + t * dz) / 2500.0)


@njit(cache=True, inline='always')
def carpet_material(x: float, y: float, ext_x: float, ext_y: float, ground: np.ndarray,
                    mask: np.int64) -> tuple[int, int]:
    """(material, object) of the carpet at (x, y), testing the lines of `mask` (bit k line k,
    bit CIRCLE_BIT the centre circle).

    ext_x, ext_y: the pixel's footprint on the ground (mm); a line narrower than it is drawn
    one footprint wide, so that far lines stay continuous as the camera's area sampling
    keeps them (a point sample would break them into dashes).
    """
    half = ground[G_LINE_HALF]
    wx, wy = max(0.0, 0.5 * ext_x - half), max(0.0, 0.5 * ext_y - half)
    for k in range(int(ground[G_LINES])):
        if (mask >> k) & 1:
            b = G_LINES + 1 + 4 * k
            if ground[b] - wx <= x <= ground[b + 1] + wx and ground[b + 2] - wy <= y <= ground[b + 3] + wy:
                return M_LINE, OBJ_LINE
    if (mask >> CIRCLE_BIT) & 1:
        r2 = x * x + y * y
        wr = half + max(wx, wy)
        lo, hi = ground[G_CIRCLE_R] - wr, ground[G_CIRCLE_R] + wr
        if lo * lo <= r2 <= hi * hi:
            return M_LINE, OBJ_LINE
    return M_CARPET, OBJ_CARPET


@njit(cache=True, inline='always')
def footprint(t: float, dx: float, dy: float, inv_dz: float, ex: float, ey: float,
              ez: float) -> tuple[float, float]:
    """|d(ground point)/d(pixel step e)| in x and y: t (e - (e_z / d_z) d)."""
    k = ez * inv_dz
    return abs(t * (ex - k * dx)), abs(t * (ey - k * dy))


@njit(cache=True)
def trace_ground(cam, au, bv, lens, ground, cells, hall, depth, material, objects, shade, hitx, hity
                 ) -> None:
    """Every pixel: the ground (z = 0) where its ray meets it, else the hall's walls. Carpet
    pixels test only the lines their grid cell lists (`cells`), all of them when their
    footprint is wider than the grid's margin."""
    ox, oy, oz = cam[0, 3], cam[1, 3], cam[2, 3]
    flat = AMBIENT + (1.0 - AMBIENT) * LIGHT_DIR[2]
    su, sv = -1.0 / lens[0], -1.0 / lens[1]  # ray change per pixel step in u and in v
    eux, euy, euz = su * cam[0, 1], su * cam[1, 1], su * cam[2, 1]
    evx, evy, evz = sv * cam[0, 2], sv * cam[1, 2], sv * cam[2, 2]
    hx, hy, inv = ground[G_CARPET_X], ground[G_CARPET_Y], 1.0 / ground[G_CELL]
    wide = 2.0 * (ground[G_MARGIN] + ground[G_LINE_HALF])
    last_i, last_j = cells.shape[0] - 1, cells.shape[1] - 1
    for j in range(depth.shape[0]):
        rx = cam[0, 0] + bv[j] * cam[0, 2]
        ry = cam[1, 0] + bv[j] * cam[1, 2]
        rz = cam[2, 0] + bv[j] * cam[2, 2]
        for i in range(depth.shape[1]):
            dx, dy, dz = rx + au[i] * cam[0, 1], ry + au[i] * cam[1, 1], rz + au[i] * cam[2, 1]
            mat, obj = -1, -1
            t = x = y = 0.0
            if dz < -1e-9:
                inv_dz = 1.0 / dz
                t = -oz * inv_dz
                x, y = ox + t * dx, oy + t * dy
                ux, uy = footprint(t, dx, dy, inv_dz, eux, euy, euz)
                vx, vy = footprint(t, dx, dy, inv_dz, evx, evy, evz)
                ex, ey = ux + vx, uy + vy
                if abs(x) <= hx and abs(y) <= hy:
                    mask = ALL_LINES if max(ex, ey) > wide else cells[
                        min(last_i, int((x + hx) * inv)), min(last_j, int((y + hy) * inv))]
                    mat, obj = M_CARPET, OBJ_CARPET
                    if mask != 0:
                        mat, obj = carpet_material(x, y, ex, ey, ground, mask)
                elif abs(x) <= ground[G_FLOOR_X] and abs(y) <= ground[G_FLOOR_Y]:
                    mat, obj = M_FLOOR, OBJ_FLOOR
            if mat >= 0:
                depth[j, i], shade[j, i], hitx[j, i], hity[j, i] = t, flat, x, y
            else:
                mat, obj = M_BACKGROUND, OBJ_BACKGROUND
                x, y, shade[j, i] = hall_hit(ox, oy, oz, dx, dy, dz, ground, hall)
                depth[j, i], hitx[j, i], hity[j, i] = FAR, x, y
            material[j, i], objects[j, i] = mat, obj
