"""A straightforward pure-Python oracle: the same model as `oracle_kernel`, object by object.

It exists to check the compiled kernel (same random draws, same percepts) and as the
baseline of `benchmarks/oracle.py`; the match loop uses `Oracle`.
"""

from __future__ import annotations

import math

import numpy as np

from spqr.field import Pose2D, camera_transform
from spqr.sim import oracle_kernel as K
from spqr.sim.oracle import POST_PROBE, Oracle, Rows
from spqr.sim.oracle_config import KINDS, PerceptNoise


class _Camera:
    """The camera of one frame: global pose, frustum test and robot-box occlusion."""

    def __init__(self, oracle: Oracle, pose: Pose2D, head: tuple[float, float, float],
                 robots: np.ndarray, observer: int) -> None:
        r = oracle.robot
        chain = camera_transform(*head, r, oracle._chain[0], oracle._chain[1])
        c, s = math.cos(pose.theta), math.sin(pose.theta)
        body = np.array([[c, -s, 0.0, pose.x], [s, c, 0.0, pose.y], [0, 0, 1, 0], [0, 0, 0, 1]])
        world = body @ chain
        self.rotation = world[:3, :3].tolist()
        self.origin = world[:3, 3].tolist()
        self.tan_h = math.tan(r.fov_horizontal / 2)
        self.tan_v = math.tan(r.fov_vertical / 2)
        self.focal_u = r.camera_width / 2 / self.tan_h
        self.focal_v = r.camera_height / 2 / self.tan_v
        self.size = (r.camera_width, r.camera_height)
        self.near = oracle.config.near_clip
        self.box = (oracle.config.robot_length, oracle.config.robot_width,
                    oracle.config.robot_height)
        self.robots = [tuple(row[:3]) for row in robots.tolist()]
        self.observer = observer

    def local(self, x: float, y: float, z: float) -> tuple[float, float, float]:
        d = (x - self.origin[0], y - self.origin[1], z - self.origin[2])
        rot = self.rotation
        return tuple(sum(rot[i][j] * d[i] for i in range(3)) for j in range(3))

    def in_image(self, x: float, y: float, z: float) -> bool:
        qx, qy, qz = self.local(x, y, z)
        return qx >= self.near and abs(qy) <= self.tan_h * qx and abs(qz) <= self.tan_v * qx

    def hidden(self, x: float, y: float, z: float, target: int = -1) -> bool:
        cx, cy, cz = self.origin
        length, width, height = self.box
        for k, (rx, ry, rt) in enumerate(self.robots):
            if k in (self.observer, target):
                continue
            box = Pose2D(rx, ry, rt)
            ax, ay = box.to_local(cx, cy)
            bx, by = box.to_local(x, y)
            t0, t1 = 0.0, 1.0
            for a, d, half in ((ax, bx - ax, length / 2), (ay, by - ay, width / 2)):
                if abs(d) < 1e-12:
                    t0 = 2.0 if abs(a) > half else t0
                    continue
                ta, tb = sorted(((-half - a) / d, (half - a) / d))
                t0, t1 = max(t0, ta), min(t1, tb)
            if t0 <= t1 and min(cz + t0 * (z - cz), cz + t1 * (z - cz)) <= height:
                return True
        return False

    def sees(self, x: float, y: float, z: float, target: int = -1) -> bool:
        return self.in_image(x, y, z) and not self.hidden(x, y, z, target)

    def across(self, x: float, y: float, half: float) -> tuple[float, float]:
        """Horizontal offset of length `half` perpendicular to the sight line to (x, y)."""
        sx, sy = -(y - self.origin[1]), x - self.origin[0]
        norm = math.hypot(sx, sy) + 1e-9
        return half * sx / norm, half * sy / norm

    def shadow(self, a: tuple[float, float], b: tuple[float, float], k: int
               ) -> tuple[float, float] | None:
        """The interval of segment a-b hidden behind robot k's box (the ground behind a box
        is hidden from the camera whatever its distance: the camera is no higher than it)."""
        length, width, _ = self.box
        hl, hw = length / 2, width / 2
        frame = Pose2D(*self.robots[k])
        (ax, ay), (bx, by) = frame.to_local(*a), frame.to_local(*b)
        qx, qy = frame.to_local(self.origin[0], self.origin[1])
        if abs(qx) <= hl and abs(qy) <= hw:
            return None
        corners = [(sx * hl - qx, sy * hw - qy) for sx in (-1.0, 1.0) for sy in (-1.0, 1.0)]
        angles = [math.atan2(-qx * wy + qy * wx, -qx * wx - qy * wy) for wx, wy in corners]
        (rx, ry), (lx, ly) = corners[angles.index(min(angles))], corners[angles.index(max(angles))]
        dx, dy = bx - ax, by - ay
        halves = [(rx * (ay - qy) - ry * (ax - qx), rx * dy - ry * dx),
                  (ly * (ax - qx) - lx * (ay - qy), ly * dx - lx * dy)]
        halves += [h for cond, h in ((qx > hl, (hl - ax, -dx)), (qx < -hl, (ax + hl, dx)),
                                     (qy > hw, (hw - ay, -dy)), (qy < -hw, (ay + hw, dy)))
                   if cond]
        span = _narrow(halves)
        return span if span is not None and span[0] < span[1] else None

    def unshadowed(self, a: tuple[float, float], b: tuple[float, float], t0: float,
                   t1: float) -> tuple[float, float]:
        """The longest piece of [t0, t1] of segment a-b that no robot's shadow hides."""
        pieces = [(t0, t1)]
        for k in range(len(self.robots)):
            hidden = None if k == self.observer else self.shadow(a, b, k)
            if hidden is None:
                continue
            h0, h1 = hidden
            cut = []
            for s, e in pieces:
                if h1 <= s or h0 >= e:
                    cut.append((s, e))
                    continue
                if h0 > s:
                    cut.append((s, h0))
                if h1 < e:
                    cut.append((h1, e))
            pieces = cut
        return max(pieces, key=lambda p: p[1] - p[0], default=(1.0, 0.0))

    def ground_half_planes(self) -> list[tuple[float, float, float]]:
        rot, (cx, cy, cz) = self.rotation, self.origin
        planes = []
        for n in ((self.tan_h, -1.0, 0.0), (self.tan_h, 1.0, 0.0), (self.tan_v, 0.0, -1.0),
                  (self.tan_v, 0.0, 1.0), (1.0, 0.0, 0.0)):
            nx, ny, nz = (sum(rot[i][j] * n[j] for j in range(3)) for i in range(3))
            planes.append((nx, ny, -(nx * cx + ny * cy + nz * cz)))
        a, b, k = planes[4]
        planes[4] = (a, b, k - self.near)
        return planes


def _detected(distance: float, fraction: float, noise: PerceptNoise, partial: float,
              u: float) -> bool:
    miss = noise.miss_near + (noise.miss_far - noise.miss_near) * min(
        distance / noise.max_range, 1.0)
    return u < (1.0 - miss) * fraction ** partial


def _noisy(lx: float, ly: float, noise: PerceptNoise, g_dist: float, g_bearing: float
           ) -> tuple[float, float, float, float]:
    distance = math.hypot(lx, ly) * math.exp(noise.distance_ratio * g_dist)
    bearing = math.atan2(ly, lx) + noise.bearing_sigma * g_bearing
    bearing = math.atan2(math.sin(bearing), math.cos(bearing))
    return distance, bearing, distance * math.cos(bearing), distance * math.sin(bearing)


class ReferenceOracle(Oracle):
    """`Oracle` with its kernel replaced by plain Python loops over the field's objects."""

    def _observe(self, pose: tuple[float, float, float], head: tuple[float, float, float],
                 ball: tuple[float, float, float], robots: np.ndarray, observer: int,
                 u: np.ndarray, g: np.ndarray) -> Rows:
        body = Pose2D(*pose)
        cam = _Camera(self, body, head, robots, observer)
        noise = {kind: getattr(self.config, kind) for kind in KINDS}
        u_list, g_list = u.tolist(), g.tolist()
        post_counts = self._post_counts(cam)
        rows = [self._ball(cam, body, list(ball), noise["ball"], u_list, g_list),
                *self._beacon_rows(cam, body, noise["beacon"], u_list, g_list),
                *self._post_rows(cam, body, post_counts, noise["goal"], u_list, g_list),
                *self._goal_rows(cam, body, post_counts, noise["goal"], u_list, g_list),
                *self._line_rows(cam, body, noise["line"], u_list, g_list),
                *self._robot_rows(cam, body, robots, noise["robot"], u_list, g_list)]
        return [[float(i), *row[1:], *[0.0] * (K.ROW_WIDTH - len(row))]
                for i, row in enumerate(rows) if row[0]]

    def _ball(self, cam, body, ball, noise, u, g):
        bx, by, bz = ball
        r = self.field.ball_radius
        lx, ly = body.to_local(bx, by)
        seen = False
        if math.hypot(lx, ly) <= noise.max_range and cam.sees(bx, by, bz):
            sx, sy = cam.across(bx, by, r)
            points = [(bx, by, bz), (bx + sx, by + sy, bz), (bx - sx, by - sy, bz),
                      (bx, by, bz + r), (bx, by, bz - r)]
            fraction = sum(cam.sees(*p) for p in points) / 5.0
            seen = _detected(math.hypot(lx, ly), fraction, noise, self.config.partial_power,
                             u[K.U_BALL])
        if seen:
            d, b, x, y = _noisy(lx, ly, noise, g[K.G_BALL], g[K.G_BALL + 1])
        elif u[K.U_GHOST] < self.config.ball_false_positive_rate:
            rot = cam.rotation
            yaw = math.atan2(rot[1][0], rot[0][0]) - body.theta
            b = yaw + (u[K.U_GHOST + 1] - 0.5) * 2.0 * math.atan(cam.tan_h)
            b = math.atan2(math.sin(b), math.cos(b))
            d = 200.0 + u[K.U_GHOST + 2] * (noise.max_range - 200.0)
            x, y = d * math.cos(b), d * math.sin(b)
        else:
            return [0.0] * 8
        gx, gy = body.to_global(x, y)
        qx, qy, qz = cam.local(gx, gy, bz)
        if qx <= 1.0:
            image = [cam.size[0] / 2, cam.size[1] / 2, 0.0]
        else:
            image = [cam.size[0] / 2 - cam.focal_u * qy / qx,
                     cam.size[1] / 2 - cam.focal_v * qz / qx,
                     cam.focal_u * r / math.sqrt(qx * qx + qy * qy + qz * qz)]
        return [1.0, d, b, x, y, *image]

    def _beacon_rows(self, cam, body, noise, u, g):
        rows = []
        for i, beacon in enumerate(self.field.beacons):
            rows.append([0.0, 0.0, 0.0])
            lx, ly = body.to_local(beacon.x, beacon.y)
            if math.hypot(lx, ly) > noise.max_range:
                continue
            sx, sy = cam.across(beacon.x, beacon.y, beacon.radius)
            bands = [sum(cam.sees(beacon.x + side * sx, beacon.y + side * sy, z)
                         for z in heights for side in (-1.0, 0.0, 1.0))
                     for heights in K.BAND_Z.tolist()]
            if 0 in bands:
                continue
            if _detected(math.hypot(lx, ly), sum(bands) / (3.0 * K.BAND_Z.size), noise,
                         self.config.partial_power, u[K.U_BEACON + i]):
                d, b, _, _ = _noisy(lx, ly, noise, g[K.G_BEACON + 2 * i],
                                    g[K.G_BEACON + 2 * i + 1])
                rows[-1] = [1.0, d, b]
        return rows

    def _post_heights(self) -> list[float]:
        return [f * self.field.goal_height for f in K.POST_Z_FRACTIONS.tolist()]

    def _post_counts(self, cam):
        return [sum(cam.sees(px, py, z) for z in self._post_heights())
                for px, py in self._posts.tolist()]

    def _post_rows(self, cam, body, counts, noise, u, g):
        rows = []
        for j, (px, py) in enumerate(self._posts.tolist()):
            rows.append([0.0] * 4)
            lx, ly = body.to_local(px, py)
            if counts[j] == 0 or math.hypot(lx, ly) > noise.max_range:
                continue
            if not _detected(math.hypot(lx, ly), counts[j] / 5.0, noise,
                             self.config.partial_power, u[K.U_POST + j]):
                continue
            inside = py - math.copysign(POST_PROBE, py)
            known = counts[j ^ 1] > 0 or any(cam.in_image(px, inside, z)
                                             for z in self._post_heights())
            d, b, _, _ = _noisy(lx, ly, noise, g[K.G_POST + 2 * j], g[K.G_POST + 2 * j + 1])
            rows[-1] = [1.0, float(j % 2) if known else -1.0, d, b]
        return rows

    def _goal_rows(self, cam, body, post_counts, noise, u, g):
        rows = []
        half, height = self.field.goal_width / 2, self.field.goal_height
        for k, goal in enumerate(self.field.goals.values()):
            rows.append([0.0] * 6)
            visible = [(y, math.atan2(*reversed(body.to_local(goal.line_x, y))))
                       for i in range(K.GOAL_SAMPLES)
                       for y in [-half + 2.0 * half * i / (K.GOAL_SAMPLES - 1)]
                       for f in K.GOAL_Z_FRACTIONS.tolist()
                       if cam.sees(goal.line_x, y, f * height)]
            if not visible:
                continue
            ys, bearings = [v[0] for v in visible], [v[1] for v in visible]
            lx, ly = body.to_local(goal.line_x, 0.5 * (min(ys) + max(ys)))
            dist = math.hypot(lx, ly)
            fraction = len(visible) / (K.GOAL_SAMPLES * K.GOAL_Z_FRACTIONS.size)
            if dist > noise.max_range or not _detected(dist, fraction, noise,
                                                       self.config.partial_power,
                                                       u[K.U_GOAL + k]):
                continue
            d, b, _, _ = _noisy(lx, ly, noise, g[K.G_GOAL + 2 * k], g[K.G_GOAL + 2 * k + 1])
            shift = b - math.atan2(ly, lx)
            complete = post_counts[2 * k] > 0 and post_counts[2 * k + 1] > 0
            rows[-1] = [1.0, d, b, max(bearings) + shift, min(bearings) + shift,
                        1.0 if complete else 0.0]
        return rows

    def _line_rows(self, cam, body, noise, u, g):
        planes = cam.ground_half_planes()
        rows = []
        for i, line in enumerate(self.field.lines):
            rows.append([0.0] * 7)
            s = line.segment
            span = _clip(s.x1, s.y1, s.x2, s.y2, planes, body.x, body.y, noise.max_range)
            if span is not None:
                span = cam.unshadowed((s.x1, s.y1), (s.x2, s.y2), *span)
            if span is None or (span[1] - span[0]) * s.length < self.config.min_line_length:
                continue
            ends = [body.to_local(s.x1 + t * (s.x2 - s.x1), s.y1 + t * (s.y2 - s.y1))
                    for t in span]
            middle = math.hypot(0.5 * (ends[0][0] + ends[1][0]), 0.5 * (ends[0][1] + ends[1][1]))
            if not _detected(middle, 1.0, noise, self.config.partial_power, u[K.U_LINE + i]):
                continue
            o = K.G_LINE + 4 * i
            (_, _, ax, ay), (_, _, bx, by) = (_noisy(*ends[e], noise, g[o + 2 * e],
                                                     g[o + 2 * e + 1]) for e in (0, 1))
            nx, ny = -(by - ay), bx - ax
            norm = math.hypot(nx, ny) + 1e-12
            nx, ny = nx / norm, ny / norm
            rho = nx * ax + ny * ay
            if rho < 0.0:
                nx, ny, rho = -nx, -ny, -rho
            rows[-1] = [1.0, ax, ay, bx, by, math.atan2(ny, nx), rho]
        return rows

    def _robot_rows(self, cam, body, robots, noise, u, g):
        uo, go = K.U_LINE + len(self._lines), K.G_LINE + 4 * len(self._lines)
        length, _, height = cam.box
        rows = []
        for k, (rx, ry, rt) in enumerate(cam.robots):
            rows.append([0.0] * 5)
            lx, ly = body.to_local(rx, ry)
            if k == cam.observer or math.hypot(lx, ly) > noise.max_range:
                continue
            points = [(rx + fx * length * math.cos(rt), ry + fx * length * math.sin(rt),
                       fz * height)
                      for fx, fz in zip(K.ROBOT_X_FRACTIONS.tolist(),
                                        K.ROBOT_Z_FRACTIONS.tolist(), strict=True)]
            count = sum(cam.sees(*p, target=k) for p in points)
            if count == 0 or not _detected(math.hypot(lx, ly), count / len(points), noise,
                                           self.config.partial_power, u[uo + k]):
                continue
            rows[-1] = [1.0, *_noisy(lx, ly, noise, g[go + 2 * k], g[go + 2 * k + 1])]
        return rows


def _narrow(constraints) -> tuple[float, float] | None:
    """[0, 1] narrowed to f0 + t df >= 0 for every (f0, df) (Liang-Barsky); None when one
    constraint excludes every t."""
    t0, t1 = 0.0, 1.0
    for f0, df in constraints:
        if abs(df) < 1e-12:
            if f0 < 0.0:
                return None
        elif df > 0.0:
            t0 = max(t0, -f0 / df)
        else:
            t1 = min(t1, -f0 / df)
    return t0, t1


def _clip(x1, y1, x2, y2, planes, ox, oy, max_range) -> tuple[float, float] | None:
    """Clip of a segment to half-planes a x + b y + k >= 0 and a disc."""
    dx, dy = x2 - x1, y2 - y1
    span = _narrow((a * x1 + b * y1 + k, a * dx + b * dy) for a, b, k in planes)
    if span is None:
        return None
    t0, t1 = span
    qa = dx * dx + dy * dy
    qb = (x1 - ox) * dx + (y1 - oy) * dy
    qc = (x1 - ox) ** 2 + (y1 - oy) ** 2 - max_range * max_range
    disc = qb * qb - qa * qc
    if qa == 0.0 or disc < 0.0:
        return None
    root = math.sqrt(disc)
    t0, t1 = max(t0, (-qb - root) / qa), min(t1, (-qb + root) / qa)
    return (t0, t1) if t0 <= t1 else None
