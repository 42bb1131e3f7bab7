"""Camera geometry of the oracle, compiled with numba: head chain, projection, occlusion,
and the visible ground polygon (as half-planes) that field lines are clipped to.

Frames as in `spqr.field.robot`: the camera looks along its +x, +y left, +z up. A point is
in the image when it lies inside the pinhole frustum of the ERS-7 camera (FIELD.md FOV).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.field.robot import ERS7

# columns of the `chain` array: stance and head-chain lengths (mm, rad), see camera_transform;
# the body roll (rad) last, 0 in the standing stance
CH_BODY_Z, CH_BODY_PITCH, CH_NECK_X, CH_NECK_Z, CH_NECK_LENGTH, CH_CAM_FORWARD, CH_CAM_UP = (
    range(7))
CH_BODY_ROLL = 7
# columns of the `lens` array: half-FOV tangents, focal lengths and centre (px), near clip (mm)
LN_TAN_H, LN_TAN_V, LN_FU, LN_FV, LN_CU, LN_CV, LN_NEAR = range(7)


def chain_array(robot: ERS7, body_height: float | None = None,
                body_pitch: float | None = None) -> np.ndarray:
    """The head-chain constants of `robot` in the layout `head_chain` reads."""
    return np.array([
        robot.standing_body_height if body_height is None else body_height,
        robot.standing_body_pitch if body_pitch is None else body_pitch,
        robot.neck_tilt_x, robot.neck_tilt_z, robot.neck_length,
        robot.camera_forward, robot.camera_up, 0.0,
    ])


def swayed_chains(chain: np.ndarray, sway: np.ndarray) -> np.ndarray:
    """(m, 8) chains of bodies swaying by sway[m] = (pitch, roll, height) offsets (rad, rad,
    mm) from the stance of `chain`."""
    out = np.repeat(chain[None, :], len(sway), axis=0)
    out[:, CH_BODY_PITCH] += sway[:, 0]
    out[:, CH_BODY_ROLL] += sway[:, 1]
    out[:, CH_BODY_Z] += sway[:, 2]
    return out


@njit(cache=True)
def swayed_chain(chain: np.ndarray, sway: np.ndarray, out: np.ndarray) -> None:
    """out <- the chain of one body swaying by sway = (pitch, roll, height) offsets, as one
    row of `swayed_chains` (the same sums)."""
    out[:] = chain
    out[CH_BODY_PITCH] += sway[0]
    out[CH_BODY_ROLL] += sway[1]
    out[CH_BODY_Z] += sway[2]


def lens_array(robot: ERS7, near_clip: float) -> np.ndarray:
    """Pinhole constants of the ERS-7 camera: focal lengths from image size and FOV."""
    tan_h, tan_v = math.tan(robot.fov_horizontal / 2), math.tan(robot.fov_vertical / 2)
    cu, cv = robot.camera_width / 2, robot.camera_height / 2
    return np.array([tan_h, tan_v, cu / tan_h, cv / tan_v, cu, cv, near_clip])


@njit(cache=True)
def _step(m: np.ndarray, axis: int, angle: float, tx: float, ty: float, tz: float) -> None:
    """m <- m @ Trans(tx, ty, tz) @ Rot(axis, angle) for a 3x4 [R | p], in place (no
    allocation); axis 0 = x, 1 = y, 2 = z, with the signs of `spqr.field.robot`."""
    c, s = math.cos(angle), math.sin(angle)
    for i in range(3):
        m[i, 3] += m[i, 0] * tx + m[i, 1] * ty + m[i, 2] * tz
        if axis == 0:
            a, b = m[i, 1], m[i, 2]
            m[i, 1], m[i, 2] = c * a + s * b, c * b - s * a
        elif axis == 1:
            a, b = m[i, 0], m[i, 2]
            m[i, 0], m[i, 2] = c * a - s * b, s * a + c * b
        else:
            a, b = m[i, 0], m[i, 1]
            m[i, 0], m[i, 1] = c * a + s * b, c * b - s * a


@njit(cache=True)
def _chain(m: np.ndarray, tilt: float, pan: float, nod: float, chain: np.ndarray) -> None:
    """m <- m @ (camera -> robot), the chain of `spqr.field.camera_transform`."""
    _step(m, 0, chain[CH_BODY_ROLL], 0.0, 0.0, chain[CH_BODY_Z])
    _step(m, 1, chain[CH_BODY_PITCH], 0.0, 0.0, 0.0)
    _step(m, 1, -tilt, chain[CH_NECK_X], 0.0, chain[CH_NECK_Z])
    _step(m, 2, pan, 0.0, 0.0, chain[CH_NECK_LENGTH])
    _step(m, 1, -nod, 0.0, 0.0, 0.0)
    _step(m, 2, 0.0, chain[CH_CAM_FORWARD], 0.0, chain[CH_CAM_UP])


@njit(cache=True)
def head_chain(tilt: float, pan: float, nod: float, chain: np.ndarray) -> np.ndarray:
    """Camera -> robot frame as a 3x4 [R | t]."""
    m = np.zeros((3, 4))
    m[0, 0] = m[1, 1] = m[2, 2] = 1.0
    _chain(m, tilt, pan, nod, chain)
    return m


@njit(cache=True)
def camera_in_world(x: float, y: float, theta: float, tilt: float, pan: float, nod: float,
                    chain: np.ndarray) -> np.ndarray:
    """Camera -> global frame as 3x4 [R | c] for a body at pose (x, y, theta)."""
    world = np.zeros((3, 4))
    c, s = math.cos(theta), math.sin(theta)
    world[0, 0], world[0, 1], world[1, 0], world[1, 1], world[2, 2] = c, -s, s, c, 1.0
    world[0, 3], world[1, 3] = x, y
    _chain(world, tilt, pan, nod, chain)
    return world


@njit(cache=True)
def believed_ground(world: np.ndarray, believed: np.ndarray, px: float, py: float, pz: float
                    ) -> tuple[float, float]:
    """Where a robot that believes its camera is at `believed` puts the point p that its true
    camera `world` sees: the same image ray, cast from the believed camera onto the plane
    z = pz (as perception projects pixels to the ground); p itself when the believed ray
    does not meet that plane."""
    qx, qy, qz = to_camera(world, px, py, pz)
    dx = believed[0, 0] * qx + believed[0, 1] * qy + believed[0, 2] * qz
    dy = believed[1, 0] * qx + believed[1, 1] * qy + believed[1, 2] * qz
    dz = believed[2, 0] * qx + believed[2, 1] * qy + believed[2, 2] * qz
    if dz > -1e-9 or qx <= 0.0:
        return px, py
    t = (pz - believed[2, 3]) / dz
    return believed[0, 3] + t * dx, believed[1, 3] + t * dy


@njit(cache=True)
def to_camera(world: np.ndarray, px: float, py: float, pz: float) -> tuple[float, float, float]:
    """A global point in camera coordinates: R^T (p - c)."""
    dx, dy, dz = px - world[0, 3], py - world[1, 3], pz - world[2, 3]
    return (world[0, 0] * dx + world[1, 0] * dy + world[2, 0] * dz,
            world[0, 1] * dx + world[1, 1] * dy + world[2, 1] * dz,
            world[0, 2] * dx + world[1, 2] * dy + world[2, 2] * dz)


@njit(cache=True)
def in_image(qx: float, qy: float, qz: float, lens: np.ndarray) -> bool:
    """Inside the frustum: in front of the near plane and within both half-FOVs."""
    return (qx >= lens[LN_NEAR] and abs(qy) <= lens[LN_TAN_H] * qx
            and abs(qz) <= lens[LN_TAN_V] * qx)


@njit(cache=True)
def may_be_in_image(world: np.ndarray, px: float, py: float, pz: float, radius: float,
                    lens: np.ndarray) -> bool:
    """False only when the ball of `radius` around p lies wholly outside the frustum (a cheap
    test before sampling an object point by point; true answers may still be outside)."""
    return _meets_cone(world, px, py, pz, radius, lens, lens[LN_NEAR])


@njit(cache=True)
def in_view_cone(world: np.ndarray, px: float, py: float, pz: float, radius: float,
                 lens: np.ndarray) -> bool:
    """False only when the ball of `radius` around p lies wholly outside the camera's view
    cone (the frustum's four sides from the camera centre, no near plane): such a body cannot
    cut a sight line from the camera to a point in the image."""
    return _meets_cone(world, px, py, pz, radius, lens, 0.0)


@njit(cache=True)
def _meets_cone(world: np.ndarray, px: float, py: float, pz: float, radius: float,
                lens: np.ndarray, near: float) -> bool:
    """Whether the ball of `radius` around p may reach the frustum's four sides beyond the
    plane qx = near (exact for each plane on its own, so a true answer may still miss)."""
    qx, qy, qz = to_camera(world, px, py, pz)
    th, tv = lens[LN_TAN_H], lens[LN_TAN_V]
    if qx < near - radius:
        return False
    if th * qx - abs(qy) < -radius * math.sqrt(1.0 + th * th):
        return False
    return tv * qx - abs(qz) >= -radius * math.sqrt(1.0 + tv * tv)


@njit(cache=True)
def occluded(world: np.ndarray, px: float, py: float, pz: float, robots: np.ndarray,
             trig: np.ndarray, skip_a: int, skip_b: int, box: np.ndarray) -> bool:
    """Whether the sight line camera -> p passes through another robot's body box.

    Boxes are box[0] x box[1] (length x width, mm) around each robot's pose, box[2] high;
    robots skip_a and skip_b (the observer, the target itself) are ignored, and so are those
    with trig[k, 2] == 0 (cos, sin of the heading, and whether the body is in the camera's
    view cone: `in_view_cone`; p must be in the image, so its sight line is in the cone).
    """
    cx, cy, cz = world[0, 3], world[1, 3], world[2, 3]
    hl, hw, height = box[0] / 2, box[1] / 2, box[2]
    for k in range(robots.shape[0]):
        if k == skip_a or k == skip_b or trig[k, 2] == 0.0:
            continue
        co, si = trig[k, 0], trig[k, 1]
        ox, oy = cx - robots[k, 0], cy - robots[k, 1]
        ex, ey = px - robots[k, 0], py - robots[k, 1]
        ax, ay = co * ox + si * oy, -si * ox + co * oy
        dx, dy = co * ex + si * ey - ax, -si * ex + co * ey - ay
        t0, t1 = 0.0, 1.0
        for a, d, half in ((ax, dx, hl), (ay, dy, hw)):
            if abs(d) < 1e-12:
                if abs(a) > half:
                    t0 = 2.0
            else:
                ta, tb = (-half - a) / d, (half - a) / d
                if ta > tb:
                    ta, tb = tb, ta
                t0, t1 = max(t0, ta), min(t1, tb)
        if t0 <= t1 and min(cz + t0 * (pz - cz), cz + t1 * (pz - cz)) <= height:
            return True
    return False


@njit(cache=True)
def sighted(world: np.ndarray, px: float, py: float, pz: float, lens: np.ndarray,
            robots: np.ndarray, trig: np.ndarray, skip_a: int, skip_b: int,
            box: np.ndarray) -> bool:
    """In the image and not hidden behind a robot."""
    qx, qy, qz = to_camera(world, px, py, pz)
    return in_image(qx, qy, qz, lens) and not occluded(
        world, px, py, pz, robots, trig, skip_a, skip_b, box)


@njit(cache=True)
def ground_half_planes(world: np.ndarray, lens: np.ndarray) -> np.ndarray:
    """The visible ground as rows (a, b, k): a x + b y + k >= 0 for the four frustum sides
    and the near plane (the frustum meets the ground z = 0 in a convex polygon)."""
    planes = np.empty((5, 3))
    for i in range(5):
        n0 = lens[LN_TAN_H] if i < 2 else (lens[LN_TAN_V] if i < 4 else 1.0)
        n1 = -1.0 if i == 0 else (1.0 if i == 1 else 0.0)
        n2 = -1.0 if i == 2 else (1.0 if i == 3 else 0.0)
        nx = world[0, 0] * n0 + world[0, 1] * n1 + world[0, 2] * n2
        ny = world[1, 0] * n0 + world[1, 1] * n1 + world[1, 2] * n2
        nz = world[2, 0] * n0 + world[2, 1] * n1 + world[2, 2] * n2
        planes[i, 0], planes[i, 1] = nx, ny
        planes[i, 2] = -(nx * world[0, 3] + ny * world[1, 3] + nz * world[2, 3])
    planes[4, 2] -= lens[LN_NEAR]
    return planes


@njit(cache=True)
def clip_segment(x1: float, y1: float, x2: float, y2: float, planes: np.ndarray,
                 ox: float, oy: float, max_range: float) -> tuple[float, float]:
    """Parameter interval [t0, t1] of the segment inside the half-planes and the range disc
    around (ox, oy) (Liang-Barsky); empty when t0 > t1."""
    dx, dy = x2 - x1, y2 - y1
    t0, t1 = 0.0, 1.0
    for i in range(planes.shape[0]):
        f0 = planes[i, 0] * x1 + planes[i, 1] * y1 + planes[i, 2]
        df = planes[i, 0] * dx + planes[i, 1] * dy
        if abs(df) < 1e-12:
            if f0 < 0.0:
                return 1.0, 0.0
        elif df > 0.0:
            t0 = max(t0, -f0 / df)
        else:
            t1 = min(t1, -f0 / df)
    # |p(t) - o|^2 <= R^2: a t^2 + 2 b t + c <= 0
    a = dx * dx + dy * dy
    b = (x1 - ox) * dx + (y1 - oy) * dy
    c = (x1 - ox) ** 2 + (y1 - oy) ** 2 - max_range * max_range
    disc = b * b - a * c
    if a == 0.0 or disc < 0.0:
        return 1.0, 0.0
    root = math.sqrt(disc)
    return max(t0, (-b - root) / a), min(t1, (-b + root) / a)


@njit(cache=True)
def _clip_half(f0: float, df: float, t0: float, t1: float) -> tuple[float, float]:
    """Clip [t0, t1] to f0 + t df >= 0."""
    if abs(df) < 1e-12:
        return (t0, t1) if f0 >= 0.0 else (1.0, 0.0)
    if df > 0.0:
        return max(t0, -f0 / df), t1
    return t0, min(t1, -f0 / df)


@njit(cache=True)
def ground_shadow(x1: float, y1: float, x2: float, y2: float, cx: float, cy: float,
                  rx: float, ry: float, co: float, si: float, hl: float, hw: float
                  ) -> tuple[float, float]:
    """Parameter interval of a ground segment hidden behind one robot's box from a camera
    above (cx, cy): the segment clipped to the box's shadow, the cone of sight lines through
    the box beyond its camera-facing sides (empty when t0 > t1).

    The whole shadow is hidden because the ERS-7 camera (at most ~260 mm, head raised) is no
    higher than a robot box (250 mm): a sight line down to the ground behind a box meets it.
    """
    ox, oy = x1 - rx, y1 - ry
    ax, ay = co * ox + si * oy, -si * ox + co * oy
    ex, ey = x2 - rx, y2 - ry
    dx, dy = co * ex + si * ey - ax, -si * ex + co * ey - ay
    qx, qy = co * (cx - rx) + si * (cy - ry), -si * (cx - rx) + co * (cy - ry)
    if abs(qx) <= hl and abs(qy) <= hw:
        return 1.0, 0.0
    # the tangent corners: least and greatest angle about the line of sight to the centre
    lo, hi = math.inf, -math.inf
    rx_, ry_, lx_, ly_ = 0.0, 0.0, 0.0, 0.0
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            wx, wy = sx * hl - qx, sy * hw - qy
            angle = math.atan2(-qx * wy + qy * wx, -qx * wx - qy * wy)
            if angle < lo:
                lo, rx_, ry_ = angle, wx, wy
            if angle > hi:
                hi, lx_, ly_ = angle, wx, wy
    t0, t1 = 0.0, 1.0
    t0, t1 = _clip_half(rx_ * (ay - qy) - ry_ * (ax - qx), rx_ * dy - ry_ * dx, t0, t1)
    t0, t1 = _clip_half(ly_ * (ax - qx) - lx_ * (ay - qy), ly_ * dx - lx_ * dy, t0, t1)
    if qx > hl:
        t0, t1 = _clip_half(hl - ax, -dx, t0, t1)
    if qx < -hl:
        t0, t1 = _clip_half(ax + hl, dx, t0, t1)
    if qy > hw:
        t0, t1 = _clip_half(hw - ay, -dy, t0, t1)
    if qy < -hw:
        t0, t1 = _clip_half(ay + hw, dy, t0, t1)
    return t0, t1


@njit(cache=True)
def longest_unshadowed(x1: float, y1: float, x2: float, y2: float, t0: float, t1: float,
                       cx: float, cy: float, robots: np.ndarray, trig: np.ndarray,
                       observer: int, box: np.ndarray) -> tuple[float, float]:
    """The longest piece of [t0, t1] of a ground segment that no robot's shadow hides."""
    n = robots.shape[0]
    starts, ends = np.empty(n + 2), np.empty(n + 2)
    starts[0], ends[0], pieces = t0, t1, 1
    for k in range(n):
        if k == observer:
            continue
        h0, h1 = ground_shadow(x1, y1, x2, y2, cx, cy, robots[k, 0], robots[k, 1],
                               trig[k, 0], trig[k, 1], box[0] / 2, box[1] / 2)
        if h0 >= h1:
            continue
        for j in range(pieces):
            s, e = starts[j], ends[j]
            if h1 <= s or h0 >= e:
                continue
            if h0 > s and h1 < e:  # the shadow splits the piece in two
                ends[j] = h0
                starts[pieces], ends[pieces] = h1, e
                pieces += 1
            elif h0 > s:
                ends[j] = h0
            elif h1 < e:
                starts[j] = h1
            else:
                starts[j], ends[j] = 1.0, 0.0
    best = 0
    for j in range(1, pieces):
        if ends[j] - starts[j] > ends[best] - starts[best]:
            best = j
    return starts[best], ends[best]
