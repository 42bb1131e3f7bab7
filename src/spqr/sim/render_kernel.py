"""The camera renderer's numba kernels: ray casting of the scene, exposure, YUV encoding.

One frame: `trace_ground` casts every pixel's ray at the ground (carpet, lines, floor, or the
hall above the horizon), `trace_boxes` / `trace_cylinders` / `trace_ball` overwrite the
pixels where a nearer surface is hit (each only inside the object's projected bounding box),
`expose` applies the illuminant and the camera (`spqr.sim.lighting`), `encode` the gamma, YUV,
saturation and noise. Rays are in the global frame, scaled to unit camera depth, so a ray
parameter t is the hit's depth along the optical axis (mm). Scene layout: `render_scene`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.sim.lighting import (
    L_B,
    L_BLUR_U,
    L_BLUR_V,
    L_DARK,
    L_FRAME,
    L_GAIN,
    L_GX,
    L_GY,
    L_INTENSITY,
    L_INV_SOFT,
    L_NOISE_UV,
    L_NOISE_Y,
    L_NX,
    L_NY,
    L_R,
    L_SAT,
    L_SEED,
)
from spqr.sim.render_scene import (
    B_COS,
    B_MARK,
    B_MARK_MAT,
    B_MAT,
    B_OBJ,
    B_SIN,
    B_X,
    B_X0,
    B_Y,
    C_BAND0,
    C_BAND1,
    C_MAT0,
    C_MAT1,
    C_MAT2,
    C_OBJ,
    C_R,
    C_X,
    C_Y,
    C_Z1,
    CIRCLE_BIT,
    G_BALL_R,
    G_CARPET_X,
    G_CARPET_Y,
    G_CELL,
    G_CIRCLE_R,
    G_FLOOR_X,
    G_FLOOR_Y,
    G_LINE_HALF,
    G_LINES,
    G_MARGIN,
    M_BACKGROUND,
    M_BALL,
    M_CARPET,
    M_FLOOR,
    M_LINE,
    OBJ_BACKGROUND,
    OBJ_BALL,
    OBJ_CARPET,
    OBJ_FLOOR,
    OBJ_LINE,
)

LIGHT_DIR = np.array([0.25, 0.15, 0.956])  # overhead lamps, slightly towards +x +y (unit)
AMBIENT = 0.55  # share of light reaching a surface whatever its orientation (hall diffuse)
SPECULAR = 0.25  # highlight strength on the ball
ALL_LINES = np.int64(-1)  # a line mask with every bit set
NEAR = 1.0  # mm: hits nearer than this along the axis are ignored
FAR = 1e9  # depth of the background
# splitmix64 constants (Steele et al. 2014): one 64-bit hash per pixel feeds its noise
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)
SUM4_STD = 147.80  # std of the sum of four uniform bytes
SUM2_STD = 104.51  # std of the sum of two


@njit(cache=True, inline='always')
def mix64(z: np.uint64) -> np.uint64:
    """The splitmix64 finaliser: a well-mixed 64-bit hash of z."""
    z = (z ^ (z >> np.uint64(30))) * _MIX1
    z = (z ^ (z >> np.uint64(27))) * _MIX2
    return z ^ (z >> np.uint64(31))


@njit(cache=True)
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


@njit(cache=True)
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
def footprint(t: float, dx: float, dy: float, dz: float, ex: float, ey: float, ez: float
              ) -> tuple[float, float]:
    """|d(ground point)/d(pixel step e)| in x and y: t (e - (e_z / d_z) d)."""
    k = ez / dz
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
                t = -oz / dz
                x, y = ox + t * dx, oy + t * dy
                ux, uy = footprint(t, dx, dy, dz, su * cam[0, 1], su * cam[1, 1], su * cam[2, 1])
                vx, vy = footprint(t, dx, dy, dz, sv * cam[0, 2], sv * cam[1, 2], sv * cam[2, 2])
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


@njit(cache=True)
def pixel_window(cam, lens, x0, x1, y0, y1, z0, z1, width, height) -> tuple[int, int, int, int]:
    """Columns [i0, i1) and rows [j0, j1) that may show the global box [x0,x1]x[y0,y1]x[z0,z1]:
    the bounding box of the projection of its part in front of the near plane (corners in
    front, and where edges cross the near plane); empty when it lies wholly outside one
    side of the view frustum."""
    fu, fv, cu, cv = lens[0], lens[1], lens[2], lens[3]
    q = np.empty((8, 3))
    left = right = top = bottom = 0
    for k in range(8):
        rx = (x1 if k & 1 else x0) - cam[0, 3]
        ry = (y1 if k & 2 else y0) - cam[1, 3]
        rz = (z1 if k & 4 else z0) - cam[2, 3]
        for a in range(3):
            q[k, a] = cam[0, a] * rx + cam[1, a] * ry + cam[2, a] * rz
        left += cu * q[k, 0] - fu * q[k, 1] < 0.0
        right += fu * q[k, 1] + (width - cu) * q[k, 0] < 0.0
        top += cv * q[k, 0] - fv * q[k, 2] < 0.0
        bottom += fv * q[k, 2] + (height - cv) * q[k, 0] < 0.0
    if left == 8 or right == 8 or top == 8 or bottom == 8:
        return 0, 0, 0, 0
    umin, umax, vmin, vmax = 1e30, -1e30, 1e30, -1e30
    for k in range(8):
        for bit in (0, 1, 2, 4):  # the corner itself, then its edges to higher corners
            if bit == 0:
                if q[k, 0] < NEAR:
                    continue
                qx, qy, qz = q[k, 0], q[k, 1], q[k, 2]
            else:
                m = k | bit
                if k & bit or (q[k, 0] < NEAR) == (q[m, 0] < NEAR):
                    continue
                f = (NEAR - q[k, 0]) / (q[m, 0] - q[k, 0])
                qx = NEAR
                qy = q[k, 1] + f * (q[m, 1] - q[k, 1])
                qz = q[k, 2] + f * (q[m, 2] - q[k, 2])
            u, v = cu - fu * qy / qx, cv - fv * qz / qx
            umin, umax, vmin, vmax = min(umin, u), max(umax, u), min(vmin, v), max(vmax, v)
    if umin > umax:
        return 0, 0, 0, 0  # wholly behind the near plane
    i0 = min(width, max(0, int(math.floor(max(-1.0, umin)))))
    i1 = min(width, max(0, int(math.ceil(min(width + 1.0, umax))) + 1))
    j0 = min(height, max(0, int(math.floor(max(-1.0, vmin)))))
    j1 = min(height, max(0, int(math.ceil(min(height + 1.0, vmax))) + 1))
    return i0, max(i0, i1), j0, max(j0, j1)


@njit(cache=True, inline='always')
def lambert(nx: float, ny: float, nz: float) -> float:
    """Shading of a surface with unit normal n under the overhead light plus ambient."""
    d = nx * LIGHT_DIR[0] + ny * LIGHT_DIR[1] + nz * LIGHT_DIR[2]
    return AMBIENT + (1.0 - AMBIENT) * max(0.0, d)


@njit(cache=True, inline='always')
def _slab(o: float, d: float, lo: float, hi: float, t0: float, t1: float, axis: int,
          face: int) -> tuple[float, float, int]:
    """One slab of the ray-box test: the entry face is +-(axis + 1)."""
    if abs(d) < 1e-12:
        if o < lo or o > hi:
            return 1.0, 0.0, face
        return t0, t1, face
    ta, tb = (lo - o) / d, (hi - o) / d
    side = -(axis + 1)
    if ta > tb:
        ta, tb, side = tb, ta, axis + 1
    if ta > t0:
        t0, face = ta, side
    return t0, min(t1, tb), face


@njit(cache=True, inline='always')
def hit_box(box, ox, oy, oz, dx, dy, dz) -> tuple[float, int]:
    """Depth and entry face (+-1 x, +-2 y, +-3 z, local) of the ray into an oriented box;
    depth FAR when missed or when the camera is inside."""
    c, s = box[B_COS], box[B_SIN]
    rx, ry = ox - box[B_X], oy - box[B_Y]
    lx, ly = c * rx + s * ry, -s * rx + c * ry
    ldx, ldy = c * dx + s * dy, -s * dx + c * dy
    t0, t1, face = NEAR, FAR, 0
    t0, t1, face = _slab(lx, ldx, box[B_X0], box[B_X0 + 1], t0, t1, 0, face)
    t0, t1, face = _slab(ly, ldy, box[B_X0 + 2], box[B_X0 + 3], t0, t1, 1, face)
    t0, t1, face = _slab(oz, dz, box[B_X0 + 4], box[B_X0 + 5], t0, t1, 2, face)
    if t0 > t1 or face == 0:
        return FAR, 0
    return t0, face


@njit(cache=True)
def box_window(cam, lens, box, width, height) -> tuple[int, int, int, int]:
    """Pixel window of an oriented box (its global axis-aligned bound)."""
    c, s = box[B_COS], box[B_SIN]
    ax = max(abs(box[B_X0]), abs(box[B_X0 + 1]))
    ay = max(abs(box[B_X0 + 2]), abs(box[B_X0 + 3]))
    ex, ey = abs(c) * ax + abs(s) * ay, abs(s) * ax + abs(c) * ay
    return pixel_window(cam, lens, box[B_X] - ex, box[B_X] + ex, box[B_Y] - ey, box[B_Y] + ey,
                        box[B_X0 + 4], box[B_X0 + 5], width, height)


@njit(cache=True)
def trace_boxes(cam, au, bv, lens, boxes, depth, material, objects, shade, hitx, hity) -> None:
    """Goal walls and robot blocks over the pixels they cover."""
    h, w = depth.shape
    ox, oy, oz = cam[0, 3], cam[1, 3], cam[2, 3]
    for b in range(boxes.shape[0]):
        box = boxes[b]
        i0, i1, j0, j1 = box_window(cam, lens, box, w, h)
        c, s = box[B_COS], box[B_SIN]
        for j in range(j0, j1):
            for i in range(i0, i1):
                dx = cam[0, 0] + au[i] * cam[0, 1] + bv[j] * cam[0, 2]
                dy = cam[1, 0] + au[i] * cam[1, 1] + bv[j] * cam[1, 2]
                dz = cam[2, 0] + au[i] * cam[2, 1] + bv[j] * cam[2, 2]
                t, face = hit_box(box, ox, oy, oz, dx, dy, dz)
                if t >= depth[j, i]:
                    continue
                x, y = ox + t * dx, oy + t * dy
                sign = 1.0 if face > 0 else -1.0
                axis = abs(face)
                lnx, lny = (sign if axis == 1 else 0.0), (sign if axis == 2 else 0.0)
                mat = int(box[B_MAT])
                if box[B_MARK] > 0.0 and face != -3:
                    local_x = c * (x - box[B_X]) + s * (y - box[B_Y])
                    if abs(local_x) < box[B_MARK]:
                        mat = int(box[B_MARK_MAT])
                depth[j, i], material[j, i], objects[j, i] = t, mat, int(box[B_OBJ])
                shade[j, i] = lambert(c * lnx - s * lny, s * lnx + c * lny,
                                      sign if axis == 3 else 0.0)
                hitx[j, i], hity[j, i] = x, y


@njit(cache=True, inline='always')
def hit_cylinder(cyl, ox, oy, oz, dx, dy, dz) -> tuple[float, float, float, float, bool]:
    """Depth, unit normal and whether the cap was hit, of a ray into an upright cylinder
    standing on the ground (depth FAR when missed)."""
    r, top = cyl[C_R], cyl[C_Z1]
    mx, my = ox - cyl[C_X], oy - cyl[C_Y]
    a = dx * dx + dy * dy
    if a > 1e-12:
        b = mx * dx + my * dy
        disc = b * b - a * (mx * mx + my * my - r * r)
        if disc >= 0.0:
            t = (-b - math.sqrt(disc)) / a
            z = oz + t * dz
            if t >= NEAR and 0.0 <= z <= top:
                return t, (mx + t * dx) / r, (my + t * dy) / r, 0.0, False
    if oz > top and dz < 0.0:
        t = (top - oz) / dz
        px, py = mx + t * dx, my + t * dy
        if t >= NEAR and px * px + py * py <= r * r:
            return t, 0.0, 0.0, 1.0, True
    return FAR, 0.0, 0.0, 0.0, False


@njit(cache=True)
def trace_cylinders(cam, au, bv, lens, cylinders, depth, material, objects, shade, hitx,
                    hity) -> None:
    """Goal posts and beacons (white base, bottom band, top band) over the pixels they cover."""
    h, w = depth.shape
    ox, oy, oz = cam[0, 3], cam[1, 3], cam[2, 3]
    for k in range(cylinders.shape[0]):
        cyl = cylinders[k]
        r = cyl[C_R]
        i0, i1, j0, j1 = pixel_window(cam, lens, cyl[C_X] - r, cyl[C_X] + r, cyl[C_Y] - r,
                                      cyl[C_Y] + r, 0.0, cyl[C_Z1], w, h)
        for j in range(j0, j1):
            for i in range(i0, i1):
                dx = cam[0, 0] + au[i] * cam[0, 1] + bv[j] * cam[0, 2]
                dy = cam[1, 0] + au[i] * cam[1, 1] + bv[j] * cam[1, 2]
                dz = cam[2, 0] + au[i] * cam[2, 1] + bv[j] * cam[2, 2]
                t, nx, ny, nz, cap = hit_cylinder(cyl, ox, oy, oz, dx, dy, dz)
                if t >= depth[j, i]:
                    continue
                z = oz + t * dz
                if cap or z >= cyl[C_BAND1]:
                    mat = int(cyl[C_MAT2])
                elif z >= cyl[C_BAND0]:
                    mat = int(cyl[C_MAT1])
                else:
                    mat = int(cyl[C_MAT0])
                depth[j, i], material[j, i], objects[j, i] = t, mat, int(cyl[C_OBJ])
                shade[j, i] = lambert(nx, ny, nz)
                hitx[j, i], hity[j, i] = ox + t * dx, oy + t * dy


@njit(cache=True, inline='always')
def hit_sphere(cx, cy, cz, r, ox, oy, oz, dx, dy, dz) -> float:
    """Depth of the ray's first hit on a sphere (FAR when missed)."""
    mx, my, mz = ox - cx, oy - cy, oz - cz
    a = dx * dx + dy * dy + dz * dz
    b = mx * dx + my * dy + mz * dz
    disc = b * b - a * (mx * mx + my * my + mz * mz - r * r)
    if disc < 0.0:
        return FAR
    t = (-b - math.sqrt(disc)) / a
    return t if t >= NEAR else FAR


@njit(cache=True, inline='always')
def ball_shade(nx, ny, nz, dx, dy, dz) -> float:
    """Lambert plus a Blinn-Phong highlight: the ball is the only glossy object."""
    inv = 1.0 / math.sqrt(dx * dx + dy * dy + dz * dz)
    hx, hy, hz = LIGHT_DIR[0] - dx * inv, LIGHT_DIR[1] - dy * inv, LIGHT_DIR[2] - dz * inv
    hn = math.sqrt(hx * hx + hy * hy + hz * hz)
    spec = max(0.0, (nx * hx + ny * hy + nz * hz) / hn) ** 24
    return lambert(nx, ny, nz) + SPECULAR * spec


@njit(cache=True)
def trace_ball(cam, au, bv, lens, ball, ground, depth, material, objects, shade, hitx,
               hity) -> None:
    """The orange ball (a sphere resting on the carpet at ball = (x, y))."""
    h, w = depth.shape
    r = ground[G_BALL_R]
    cx, cy, cz = ball[0], ball[1], r
    ox, oy, oz = cam[0, 3], cam[1, 3], cam[2, 3]
    i0, i1, j0, j1 = pixel_window(cam, lens, cx - r, cx + r, cy - r, cy + r, 0.0, 2 * r, w, h)
    for j in range(j0, j1):
        for i in range(i0, i1):
            dx = cam[0, 0] + au[i] * cam[0, 1] + bv[j] * cam[0, 2]
            dy = cam[1, 0] + au[i] * cam[1, 1] + bv[j] * cam[1, 2]
            dz = cam[2, 0] + au[i] * cam[2, 1] + bv[j] * cam[2, 2]
            t = hit_sphere(cx, cy, cz, r, ox, oy, oz, dx, dy, dz)
            if t >= depth[j, i]:
                continue
            x, y, z = ox + t * dx, oy + t * dy, oz + t * dz
            depth[j, i], material[j, i], objects[j, i] = t, M_BALL, OBJ_BALL
            shade[j, i] = ball_shade((x - cx) / r, (y - cy) / r, (z - cz) / r, dx, dy, dz)
            hitx[j, i], hity[j, i] = x, y


@njit(cache=True, inline='always')
def illuminance(x, y, intensity, gx, gy, dark, nx, ny, inv_soft, spots) -> float:
    """Illuminance relative to E_REF at a point (mm), `spqr.sim.lighting.illuminance` with
    the light array's entries passed as scalars (hoisted out of the pixel loop)."""
    ramp = max(0.05, 1.0 + gx * x + gy * y)
    s = min(1.0, max(0.0, 0.5 + (nx * x + ny * y) * inv_soft))
    e = intensity * ramp * (1.0 - (1.0 - dark) * s * s * (3.0 - 2.0 * s))
    for k in range(spots.shape[0]):
        ddx, ddy = x - spots[k, 0], y - spots[k, 1]
        q = max(0.0, 1.0 - (ddx * ddx + ddy * ddy) * spots[k, 2])
        e += spots[k, 3] * q * q
    return e


@njit(cache=True)
def expose(material, shade, hitx, hity, reflectance, light, spots, vignette, linear, j0, j1
           ) -> None:
    """Linear camera signal of rows [j0, j1): gain * reflectance * shading * illuminance *
    colour * vignette."""
    gain, intensity, gx, gy = light[L_GAIN], light[L_INTENSITY], light[L_GX], light[L_GY]
    dark, nx, ny, inv_soft = light[L_DARK], light[L_NX], light[L_NY], light[L_INV_SOFT]
    cr, cg, cb = light[L_R], light[L_R + 1], light[L_B]
    for j in range(j0, j1):
        for i in range(material.shape[1]):
            m = material[j, i]
            k = gain * shade[j, i] * illuminance(hitx[j, i], hity[j, i], intensity, gx, gy,
                                                 dark, nx, ny, inv_soft, spots)
            linear[j, i, 0] = reflectance[m, 0] * k * cr * vignette[j, i, 0]
            linear[j, i, 1] = reflectance[m, 1] * k * cg * vignette[j, i, 1]
            linear[j, i, 2] = reflectance[m, 2] * k * cb * vignette[j, i, 2]


@njit(cache=True)
def motion_blur(linear, light, out) -> None:
    """Average along the image motion (L_BLUR_U, L_BLUR_V px) during the exposure."""
    h, w = linear.shape[0], linear.shape[1]
    bu, bv = light[L_BLUR_U], light[L_BLUR_V]
    n = int(math.sqrt(bu * bu + bv * bv)) + 1
    for j in range(h):
        for i in range(w):
            for ch in range(3):
                out[j, i, ch] = 0.0
            for k in range(n):
                f = (k + 0.5) / n - 0.5
                ii = min(w - 1, max(0, int(i + 0.5 + f * bu)))
                jj = min(h - 1, max(0, int(j + 0.5 + f * bv)))
                for ch in range(3):
                    out[j, i, ch] += linear[jj, ii, ch] / n


@njit(cache=True, inline='always')
def _byte_sum(h: np.int64, first: int, count: int) -> float:
    """Sum of `count` bytes of h from byte `first` (uniform 0..255 each)."""
    total = 0
    for k in range(first, first + count):
        total += (h >> (8 * k)) & 255
    return float(total)


@njit(cache=True, inline='always')
def noise_key(light: np.ndarray) -> np.uint64:
    """The frame's hash key from the lighting seed and the frame number."""
    return mix64(np.uint64(int(light[L_SEED])) * _GOLDEN + np.uint64(int(light[L_FRAME])))


@njit(cache=True, inline='always')
def encode_pixel(r, g, b, j, i, width, key, sat, noise_y, noise_uv, table, yuv) -> None:
    """Linear RGB of pixel (j, i) -> gamma (table over [0, 1]), BT.601 YUV as OpenCV, saturation, noise."""
    top = table.shape[0] - 1
    r = table[int(min(1.0, max(0.0, r)) * top + 0.5)]
    g = table[int(min(1.0, max(0.0, g)) * top + 0.5)]
    b = table[int(min(1.0, max(0.0, b)) * top + 0.5)]
    y = 0.299 * r + 0.587 * g + 0.114 * b
    u = 0.492 * sat * (b - y)
    v = 0.877 * sat * (r - y)
    h = np.int64(mix64(key + np.uint64(j * width + i)))  # the same 64 bits, signed
    y += noise_y * (_byte_sum(h, 0, 4) - 510.0)
    u += noise_uv * (_byte_sum(h, 4, 2) - 255.0)
    v += noise_uv * (_byte_sum(h, 6, 2) - 255.0)
    yuv[j, i, 0] = int(min(255.0, max(0.0, y)) + 0.5)
    yuv[j, i, 1] = int(min(255.0, max(0.0, u + 128.0)) + 0.5)
    yuv[j, i, 2] = int(min(255.0, max(0.0, v + 128.0)) + 0.5)


@njit(cache=True)
def encode(linear, material, light, table, material_label, yuv, labels, j0, j1) -> None:
    """The YUV image of a linear signal, and each pixel's colour-class label, rows [j0, j1)."""
    key = noise_key(light)
    sat, noise_y, noise_uv = light[L_SAT], light[L_NOISE_Y] / SUM4_STD, light[L_NOISE_UV] / SUM2_STD
    w = material.shape[1]
    for j in range(j0, j1):
        for i in range(w):
            encode_pixel(linear[j, i, 0], linear[j, i, 1], linear[j, i, 2], j, i, w, key, sat,
                         noise_y, noise_uv, table, yuv)
            labels[j, i] = material_label[material[j, i]]


@njit(cache=True)
def draw_frame(cam, au, bv, lens, ground, cells, hall, static_boxes, cylinders, robot_boxes,
               ball, reflectance, light, spots, vignette, table, material_label, depth,
               material, objects, shade, hitx, hity, linear, blurred, yuv, labels) -> None:
    """One whole frame: trace every surface, expose, blur if the camera moved, encode."""
    trace_ground(cam, au, bv, lens, ground, cells, hall, depth, material, objects, shade,
                 hitx, hity)
    trace_boxes(cam, au, bv, lens, static_boxes, depth, material, objects, shade, hitx, hity)
    trace_boxes(cam, au, bv, lens, robot_boxes, depth, material, objects, shade, hitx, hity)
    trace_cylinders(cam, au, bv, lens, cylinders, depth, material, objects, shade, hitx, hity)
    trace_ball(cam, au, bv, lens, ball, ground, depth, material, objects, shade, hitx, hity)
    h = depth.shape[0]
    if abs(light[L_BLUR_U]) + abs(light[L_BLUR_V]) >= 0.5:
        expose(material, shade, hitx, hity, reflectance, light, spots, vignette, linear, 0, h)
        motion_blur(linear, light, blurred)
        encode(blurred, material, light, table, material_label, yuv, labels, 0, h)
        return
    for j in range(h):  # row by row: each row's signal is encoded while still in cache
        expose(material, shade, hitx, hity, reflectance, light, spots, vignette, linear, j, j + 1)
        encode(linear, material, light, table, material_label, yuv, labels, j, j + 1)
