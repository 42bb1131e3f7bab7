"""Ray casting of the objects on the field: goal walls and robot blocks (boxes), goal posts
and beacons (upright cylinders), the ball (a sphere).

Each object is traced only over its pixel window (the bounding box of its projection) and
overwrites a pixel where it is nearer than what the pixel shows so far. Scene layout:
`render_scene`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.sim.render_scene import (
    AMBIENT,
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
    FAR,
    G_BALL_R,
    LIGHT_DIR,
    M_BALL,
    M_CARPET,
    M_FLOOR,
    M_LINE,
    NEAR,
    OBJ_BALL,
    SHADOW_DEPTH,
    SHADOW_X,
    SHADOW_Y,
    SPECULAR,
)


@njit(cache=True)
def corner_window(cam, lens, corners, width, height) -> tuple[int, int, int, int]:
    """Columns [i0, i1) and rows [j0, j1) that may show a box given by its 8 global corners
    (corner k at the low or high end of axis a as bit a of k is 0 or 1): the bounding box of
    the projection of its part in front of the near plane (corners in front, and where edges
    cross the near plane); empty when it lies wholly outside one side of the view frustum."""
    fu, fv, cu, cv = lens[0], lens[1], lens[2], lens[3]
    q = np.empty((8, 3))
    left = right = top = bottom = 0
    for k in range(8):
        rx, ry, rz = corners[k, 0] - cam[0, 3], corners[k, 1] - cam[1, 3], corners[k, 2] - cam[2, 3]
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


@njit(cache=True)
def pixel_window(cam, lens, x0, x1, y0, y1, z0, z1, width, height) -> tuple[int, int, int, int]:
    """Pixel window of the global axis-aligned box [x0,x1]x[y0,y1]x[z0,z1]."""
    corners = np.empty((8, 3))
    for k in range(8):
        corners[k, 0] = x1 if k & 1 else x0
        corners[k, 1] = y1 if k & 2 else y0
        corners[k, 2] = z1 if k & 4 else z0
    return corner_window(cam, lens, corners, width, height)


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
    """Pixel window of an oriented box (its 8 true corners)."""
    c, s = box[B_COS], box[B_SIN]
    corners = np.empty((8, 3))
    for k in range(8):
        lx = box[B_X0 + 1] if k & 1 else box[B_X0]
        ly = box[B_X0 + 3] if k & 2 else box[B_X0 + 2]
        corners[k, 0] = box[B_X] + c * lx - s * ly
        corners[k, 1] = box[B_Y] + s * lx + c * ly
        corners[k, 2] = box[B_X0 + 5] if k & 4 else box[B_X0 + 4]
    return corner_window(cam, lens, corners, width, height)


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


@njit(cache=True)
def shade_shadows(cam, lens, boxes, material, shade, hitx, hity) -> None:
    """Soft shadows on the ground under the robots: the ground pixels within an ellipse
    under each marked (body) block darken by up to SHADOW_DEPTH at its centre."""
    h, w = material.shape
    reach = max(SHADOW_X, SHADOW_Y)
    for b in range(boxes.shape[0]):
        box = boxes[b]
        if box[B_MARK] <= 0.0:
            continue  # the body casts the shadow, for the whole robot
        c, s, bx, by = box[B_COS], box[B_SIN], box[B_X], box[B_Y]
        i0, i1, j0, j1 = pixel_window(cam, lens, bx - reach, bx + reach, by - reach,
                                      by + reach, 0.0, 0.0, w, h)
        for j in range(j0, j1):
            for i in range(i0, i1):
                m = material[j, i]
                if m != M_CARPET and m != M_LINE and m != M_FLOOR:
                    continue
                dx, dy = hitx[j, i] - bx, hity[j, i] - by
                lx, ly = (c * dx + s * dy) / SHADOW_X, (c * dy - s * dx) / SHADOW_Y
                q = 1.0 - (lx * lx + ly * ly)
                if q > 0.0:
                    shade[j, i] *= 1.0 - SHADOW_DEPTH * q * q
