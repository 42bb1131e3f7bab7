"""The renderer again in plain numpy, whole-image array operations instead of pixel loops.

The same scene, surfaces, shading, lighting and noise as `render_kernel`, without its
accelerations (no pixel windows around objects, no line grid): the baseline of
`benchmarks/render_speed.py` and the check that the kernels draw what the model says.
"""

from __future__ import annotations

import numpy as np

from spqr.sim import render_develop as D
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
    G_CARPET_X,
    G_CARPET_Y,
    G_CIRCLE_R,
    G_FLOOR_X,
    G_FLOOR_Y,
    G_LINE_HALF,
    G_LINES,
    LIGHT_DIR,
    M_BACKGROUND,
    M_BALL,
    M_CARPET,
    M_FLOOR,
    M_LINE,
    MATERIAL_LABEL,
    NEAR,
    OBJ_BACKGROUND,
    OBJ_BALL,
    OBJ_CARPET,
    OBJ_FLOOR,
    OBJ_LINE,
    REFLECTANCE,
    SHADOW_DEPTH,
    SHADOW_X,
    SHADOW_Y,
    SPECULAR,
    StaticScene,
)

U64 = np.uint64


class Frame:
    """The per-pixel state of one frame: rays, nearest hit so far and its surface."""

    def __init__(self, cam: np.ndarray, au: np.ndarray, bv: np.ndarray) -> None:
        self.o = cam[:, 3]
        self.d = cam[:, 0] + au[None, :, None] * cam[:, 1] + bv[:, None, None] * cam[:, 2]
        h, w = len(bv), len(au)
        self.depth = np.full((h, w), FAR)
        self.material = np.full((h, w), M_BACKGROUND, dtype=np.int64)
        self.objects = np.full((h, w), OBJ_BACKGROUND, dtype=np.int16)
        self.shade = np.zeros((h, w))
        self.hitx = np.full((h, w), self.o[0])
        self.hity = np.full((h, w), self.o[1])

    def point(self, t: np.ndarray) -> np.ndarray:
        return self.o + t[..., None] * self.d

    def take(self, t: np.ndarray, material: np.ndarray, obj: np.ndarray | int,
             shade: np.ndarray) -> None:
        """Keep the new surface where it is nearer than what the pixel shows."""
        near = t < self.depth
        p = self.point(np.where(near, t, 0.0))
        self.depth = np.where(near, t, self.depth)
        self.material = np.where(near, material, self.material)
        self.objects = np.where(near, obj, self.objects).astype(np.int16)
        self.shade = np.where(near, shade, self.shade)
        self.hitx = np.where(near, p[..., 0], self.hitx)
        self.hity = np.where(near, p[..., 1], self.hity)


def lambert(n: np.ndarray) -> np.ndarray:
    return AMBIENT + (1.0 - AMBIENT) * np.maximum(0.0, n @ LIGHT_DIR)


def hall(f: Frame, g: np.ndarray, pattern: np.ndarray) -> None:
    """Every ray on the hall's walls at the floor's edge (the ground then covers the rest)."""
    d, o = f.d, f.o
    wx, wy = g[G_FLOOR_X], g[G_FLOOR_Y]
    with np.errstate(divide="ignore", invalid="ignore"):
        tx = np.where(np.abs(d[..., 0]) > 1e-12,
                      (np.where(d[..., 0] > 0.0, wx, -wx) - o[0]) / d[..., 0], FAR)
        ty = np.where(np.abs(d[..., 1]) > 1e-12,
                      (np.where(d[..., 1] > 0.0, wy, -wy) - o[1]) / d[..., 1], FAR)
    t = np.minimum(tx, ty)
    x, y = o[0] + t * d[..., 0], o[1] + t * d[..., 1]
    end = np.where(d[..., 0] > 0.0, wy + y, 4.0 * wy + 2.0 * wx - (wy + y))
    side = np.where(d[..., 1] > 0.0, 2.0 * wy + (wx - x), 4.0 * wy + 2.0 * wx + (wx + x))
    s = np.where(tx < ty, end, side)
    n = len(pattern)
    k = np.clip((s / (4.0 * (wx + wy)) * n).astype(np.int64), 0, n - 1)
    f.shade = pattern[k] * np.maximum(0.35, 1.0 - (o[2] + t * d[..., 2]) / 2500.0)
    f.hitx, f.hity = x, y


def footprint(t, d, inv_dz, e) -> tuple[np.ndarray, np.ndarray]:
    k = e[2] * inv_dz
    return np.abs(t * (e[0] - k * d[..., 0])), np.abs(t * (e[1] - k * d[..., 1]))


def ground(f: Frame, cam: np.ndarray, lens: np.ndarray, g: np.ndarray) -> None:
    """Carpet, lines (widened to one pixel footprint), floor."""
    d = f.d
    down = d[..., 2] < -1e-9
    inv_dz = 1.0 / np.where(down, d[..., 2], -1.0)
    t = np.where(down, -f.o[2] * inv_dz, 0.0)
    p = f.point(t)
    x, y = p[..., 0], p[..., 1]
    ux, uy = footprint(t, d, inv_dz, (-1.0 / lens[0]) * cam[:, 1])
    vx, vy = footprint(t, d, inv_dz, (-1.0 / lens[1]) * cam[:, 2])
    half = g[G_LINE_HALF]
    wx, wy = np.maximum(0.0, 0.5 * (ux + vx) - half), np.maximum(0.0, 0.5 * (uy + vy) - half)
    line = np.zeros(x.shape, dtype=bool)
    for k in range(int(g[G_LINES])):
        a, b, c, e = g[G_LINES + 1 + 4 * k: G_LINES + 5 + 4 * k]
        line |= (a - wx <= x) & (x <= b + wx) & (c - wy <= y) & (y <= e + wy)
    wr = half + np.maximum(wx, wy)
    r2 = x * x + y * y
    line |= ((g[G_CIRCLE_R] - wr) ** 2 <= r2) & (r2 <= (g[G_CIRCLE_R] + wr) ** 2)
    carpet = down & (np.abs(x) <= g[G_CARPET_X]) & (np.abs(y) <= g[G_CARPET_Y])
    floor = down & ~carpet & (np.abs(x) <= g[G_FLOOR_X]) & (np.abs(y) <= g[G_FLOOR_Y])
    material = np.where(carpet, np.where(line, M_LINE, M_CARPET), M_FLOOR)
    obj = np.where(carpet, np.where(line, OBJ_LINE, OBJ_CARPET), OBJ_FLOOR)
    flat = AMBIENT + (1.0 - AMBIENT) * LIGHT_DIR[2]
    f.take(np.where(carpet | floor, t, FAR), material, obj, np.full(t.shape, flat))


def boxes(f: Frame, rows: np.ndarray) -> None:
    """Oriented boxes by the slab method; the entry face gives the normal."""
    for box in rows:
        c, s = box[B_COS], box[B_SIN]
        rx, ry = f.o[0] - box[B_X], f.o[1] - box[B_Y]
        lo = np.array([c * rx + s * ry, -s * rx + c * ry, f.o[2]])
        d = f.d
        ld = np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1], d[..., 2]],
                      axis=-1)
        t0, t1 = np.full(d.shape[:2], NEAR), np.full(d.shape[:2], FAR)
        face = np.zeros(d.shape[:2], dtype=np.int64)
        for axis in range(3):
            lo_b, hi_b = box[B_X0 + 2 * axis], box[B_X0 + 2 * axis + 1]
            dd = ld[..., axis]
            flat = np.abs(dd) < 1e-12
            safe = np.where(flat, 1.0, dd)
            ta, tb = (lo_b - lo[axis]) / safe, (hi_b - lo[axis]) / safe
            swap = ta > tb
            ta, tb = np.where(swap, tb, ta), np.where(swap, ta, tb)
            side = np.where(swap, axis + 1, -(axis + 1))
            outside = flat & ((lo[axis] < lo_b) | (lo[axis] > hi_b))
            enter = ~flat & (ta > t0)
            face = np.where(enter, side, face)
            t0 = np.where(outside, 1.0, np.where(enter, ta, t0))
            t1 = np.where(outside, 0.0, np.where(flat, t1, np.minimum(t1, tb)))
        hit = (t0 <= t1) & (face != 0)
        t = np.where(hit, t0, FAR)
        p = f.point(np.where(hit, t, 0.0))
        sign = np.where(face > 0, 1.0, -1.0)
        axis = np.abs(face)
        lnx, lny = np.where(axis == 1, sign, 0.0), np.where(axis == 2, sign, 0.0)
        n = np.stack([c * lnx - s * lny, s * lnx + c * lny, np.where(axis == 3, sign, 0.0)], -1)
        material = np.full(t.shape, int(box[B_MAT]))
        if box[B_MARK] > 0.0:
            local_x = c * (p[..., 0] - box[B_X]) + s * (p[..., 1] - box[B_Y])
            mark = (face != -3) & (np.abs(local_x) < box[B_MARK])
            material = np.where(mark, int(box[B_MARK_MAT]), material)
        f.take(t, material, int(box[B_OBJ]), lambert(n))


def cylinders(f: Frame, rows: np.ndarray) -> None:
    """Upright cylinders: side, then the top cap; material by the height of the hit."""
    d, o = f.d, f.o
    for cyl in rows:
        r, top = cyl[C_R], cyl[C_Z1]
        mx, my = o[0] - cyl[C_X], o[1] - cyl[C_Y]
        a = d[..., 0] ** 2 + d[..., 1] ** 2
        b = mx * d[..., 0] + my * d[..., 1]
        disc = b * b - a * (mx * mx + my * my - r * r)
        ok = (a > 1e-12) & (disc >= 0.0)
        ts = np.where(ok, (-b - np.sqrt(np.where(ok, disc, 0.0))) / np.where(ok, a, 1.0), FAR)
        zs = o[2] + ts * d[..., 2]
        side = ok & (ts >= NEAR) & (zs >= 0.0) & (zs <= top)
        cap_t = (top - o[2]) / np.where(d[..., 2] < 0.0, d[..., 2], -1.0)
        px, py = mx + cap_t * d[..., 0], my + cap_t * d[..., 1]
        cap = ~side & (o[2] > top) & (d[..., 2] < 0.0) & (cap_t >= NEAR) & (
            px * px + py * py <= r * r)
        t = np.where(side, ts, np.where(cap, cap_t, FAR))
        n = np.stack([np.where(side, (mx + ts * d[..., 0]) / r, 0.0),
                      np.where(side, (my + ts * d[..., 1]) / r, 0.0),
                      np.where(cap, 1.0, 0.0)], axis=-1)
        z = o[2] + t * d[..., 2]
        material = np.where(cap | (z >= cyl[C_BAND1]), int(cyl[C_MAT2]),
                            np.where(z >= cyl[C_BAND0], int(cyl[C_MAT1]), int(cyl[C_MAT0])))
        f.take(t, material, int(cyl[C_OBJ]), lambert(n))


def ball(f: Frame, position: np.ndarray, g: np.ndarray) -> None:
    """The sphere on the carpet, Lambert plus the highlight."""
    r = g[G_BALL_R]
    centre = np.array([position[0], position[1], r])
    d, m = f.d, f.o - centre
    a = np.sum(d * d, axis=-1)
    b = d @ m
    disc = b * b - a * (m @ m - r * r)
    ok = disc >= 0.0
    t = np.where(ok, (-b - np.sqrt(np.where(ok, disc, 0.0))) / a, FAR)
    t = np.where(t >= NEAR, t, FAR)
    n = (f.point(np.where(t < FAR, t, 0.0)) - centre) / r
    view = -d / np.sqrt(a)[..., None]
    half = LIGHT_DIR + view
    half /= np.linalg.norm(half, axis=-1, keepdims=True)
    spec = np.maximum(0.0, np.sum(n * half, axis=-1)) ** 24
    f.take(t, np.full(t.shape, M_BALL), OBJ_BALL, lambert(n) + SPECULAR * spec)


def shadows(f: Frame, rows: np.ndarray) -> None:
    """Soft shadows on the visible ground under each robot's body block."""
    on_ground = np.isin(f.material, (M_CARPET, M_LINE, M_FLOOR))
    for box in rows:
        if box[B_MARK] <= 0.0:
            continue
        c, s = box[B_COS], box[B_SIN]
        dx, dy = f.hitx - box[B_X], f.hity - box[B_Y]
        lx, ly = (c * dx + s * dy) / SHADOW_X, (c * dy - s * dx) / SHADOW_Y
        q = 1.0 - (lx * lx + ly * ly)
        f.shade = np.where(on_ground & (q > 0.0), f.shade * (1.0 - SHADOW_DEPTH * q * q), f.shade)


def illuminance(x, y, light, spots) -> np.ndarray:
    ramp = np.maximum(0.05, 1.0 + light[L_GX] * x + light[L_GY] * y)
    s = np.clip(0.5 + (light[L_NX] * x + light[L_NY] * y) * light[L_INV_SOFT], 0.0, 1.0)
    e = light[L_INTENSITY] * ramp * (1.0 - (1.0 - light[L_DARK]) * s * s * (3.0 - 2.0 * s))
    for sx, sy, inv_r2, lux, _radius in spots:
        dx, dy = x - sx, y - sy
        q = np.maximum(0.0, 1.0 - (dx * dx + dy * dy) * inv_r2)
        e = e + lux * q * q
    return e


def motion_blur(linear: np.ndarray, light: np.ndarray) -> np.ndarray:
    h, w = linear.shape[:2]
    bu, bv = light[L_BLUR_U], light[L_BLUR_V]
    n = int(np.sqrt(bu * bu + bv * bv)) + 1
    jj, ii = np.mgrid[0:h, 0:w]
    out = np.zeros_like(linear)
    for k in range(n):
        fr = (k + 0.5) / n - 0.5
        si = np.clip((ii + 0.5 + fr * bu).astype(np.int64), 0, w - 1)
        sj = np.clip((jj + 0.5 + fr * bv).astype(np.int64), 0, h - 1)
        out += linear[sj, si] / n
    return out


def mix64(z: np.ndarray) -> np.ndarray:
    z = (z ^ (z >> U64(30))) * D.MIX1
    z = (z ^ (z >> U64(27))) * D.MIX2
    return z ^ (z >> U64(31))


def encode(linear: np.ndarray, light: np.ndarray, table: np.ndarray) -> np.ndarray:
    top = table.shape[0] - 1
    rgb = table[(np.clip(linear, 0.0, 1.0) * top + 0.5).astype(np.int64)]
    y = rgb @ np.array([0.299, 0.587, 0.114])
    u = 0.492 * light[L_SAT] * (rgb[..., 2] - y)
    v = 0.877 * light[L_SAT] * (rgb[..., 0] - y)
    h, w = linear.shape[:2]
    with np.errstate(over="ignore"):
        key = mix64(np.array([U64(int(light[L_SEED])) * D.GOLDEN + U64(int(light[L_FRAME]))]))
        bits = mix64(key + np.arange(h * w, dtype=U64)).reshape(h, w)
    byte = [((bits >> U64(8 * k)) & U64(255)).astype(np.float64) for k in range(8)]
    noise_y, noise_uv = light[L_NOISE_Y] / D.SUM4_STD, light[L_NOISE_UV] / D.SUM2_STD
    y = y + noise_y * (byte[0] + byte[1] + byte[2] + byte[3] - 510.0)
    u = u + noise_uv * (byte[4] + byte[5] - 255.0)
    v = v + noise_uv * (byte[6] + byte[7] - 255.0)
    planes = [y, u + 128.0, v + 128.0]
    return np.stack([(np.clip(p, 0.0, 255.0) + 0.5).astype(np.uint8) for p in planes], axis=-1)


def render_reference(cam: np.ndarray, au: np.ndarray, bv: np.ndarray, lens: np.ndarray,
                     scene: StaticScene, robot_boxes: np.ndarray, ball_xy: np.ndarray,
                     light: np.ndarray, spots: np.ndarray, vignette: np.ndarray,
                     table: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(yuv, labels, objects) of one frame; arguments as `CameraRenderer.draw` passes them."""
    f = Frame(cam, au, bv)
    hall(f, scene.ground, scene.hall)
    ground(f, cam, lens, scene.ground)
    boxes(f, scene.boxes)
    boxes(f, robot_boxes)
    cylinders(f, scene.cylinders)
    ball(f, ball_xy, scene.ground)
    shadows(f, robot_boxes)
    gain = light[L_GAIN] * f.shade * illuminance(f.hitx, f.hity, light, spots)
    linear = REFLECTANCE[f.material] * gain[..., None] * light[L_R:L_B + 1] * vignette
    if abs(light[L_BLUR_U]) + abs(light[L_BLUR_V]) >= 0.5:
        linear = motion_blur(linear, light)
    return encode(linear, light, table), MATERIAL_LABEL[f.material], f.objects
