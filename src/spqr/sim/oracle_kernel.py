"""The oracle's per-frame kernel: visibility, detection and noise for every object at once.

One numba call per robot and frame does all the geometry; the Python side only draws the
random numbers (in the fixed layout below, so a seed gives the same percepts whatever is in
view) and wraps the result rows into percept records.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.sim.visibility import (
    LN_CU,
    LN_CV,
    LN_FU,
    LN_FV,
    LN_TAN_H,
    believed_ground,
    camera_in_world,
    clip_segment,
    ground_half_planes,
    in_image,
    in_view_cone,
    longest_unshadowed,
    may_be_in_image,
    sighted,
    swayed_chain,
    to_camera,
)

# rows of the `noise` array (one per kind) and its columns (PerceptNoise fields)
K_BALL, K_BEACON, K_GOAL, K_LINE, K_ROBOT = range(5)
N_RANGE, N_DIST, N_BEARING, N_MISS_NEAR, N_MISS_FAR = range(5)
# entries of the `misc` array
(M_PARTIAL, M_GHOST, M_MIN_LINE, M_BALL_R, M_GOAL_HEIGHT, M_GOAL_HALF, M_POST_PROBE,
 M_BEACON_R) = range(8)
MISC_COUNT = 8
# uniform draws: ball detection, ghost ball (3), beacons (4), posts (4), goals (2), then one
# per field line and one per robot
U_BALL, U_GHOST, U_BEACON, U_POST, U_GOAL, U_LINE = 0, 1, 4, 8, 12, 14
# normal draws (distance, bearing pairs): ball, beacons, posts, goals, then two pairs per
# field line (its endpoints) and one pair per robot
G_BALL, G_BEACON, G_POST, G_GOAL, G_LINE = 0, 2, 10, 18, 20
# beacon band sample heights (mm): three on each colour band (FIELD.md: bands 200-300-400)
BAND_Z = np.array([[210.0, 250.0, 290.0], [310.0, 350.0, 390.0]])
POST_Z_FRACTIONS = np.array([0.1, 0.3, 0.5, 0.7, 0.9])
GOAL_Z_FRACTIONS = np.array([0.25, 0.75])
GOAL_SAMPLES = 9  # across the mouth, post to post
ROBOT_Z_FRACTIONS = np.array([0.5, 0.5, 0.5, 0.9])
ROBOT_X_FRACTIONS = np.array([0.0, 0.4, -0.4, 0.0])  # of the body length, along the heading


ROW_WIDTH = 8  # columns of the percept table (the ball row is the widest)


def draw_counts(n_lines: int, n_robots: int) -> tuple[int, int]:
    """How many uniform and normal numbers one frame consumes."""
    return U_LINE + n_lines + n_robots, G_LINE + 4 * n_lines + 2 * n_robots


@njit(cache=True)
def detected(distance: float, fraction: float, noise: np.ndarray, partial: float,
             u: float) -> bool:
    """Miss probability linear in distance, scaled by the visible fraction ** partial."""
    ratio = min(distance / noise[N_RANGE], 1.0)
    miss = noise[N_MISS_NEAR] + (noise[N_MISS_FAR] - noise[N_MISS_NEAR]) * ratio
    return u < (1.0 - miss) * fraction ** partial


@njit(cache=True)
def noisy_polar(lx: float, ly: float, noise: np.ndarray, g_dist: float, g_bearing: float
                ) -> tuple[float, float, float, float]:
    """(distance, bearing, x, y) of a robot-frame point with relative distance noise."""
    distance = math.hypot(lx, ly) * math.exp(noise[N_DIST] * g_dist)
    bearing = math.atan2(ly, lx) + noise[N_BEARING] * g_bearing
    bearing = math.atan2(math.sin(bearing), math.cos(bearing))
    return distance, bearing, distance * math.cos(bearing), distance * math.sin(bearing)


@njit(cache=True)
def _local(pose: np.ndarray, px: float, py: float) -> tuple[float, float]:
    c, s = math.cos(pose[2]), math.sin(pose[2])
    dx, dy = px - pose[0], py - pose[1]
    return c * dx + s * dy, -s * dx + c * dy


@njit(cache=True)
def _image(world: np.ndarray, pose: np.ndarray, lx: float, ly: float, z: float, radius: float,
           lens: np.ndarray) -> tuple[float, float, float]:
    """Pixel centre (u, v) and radius of a sphere at a robot-frame point."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    qx, qy, qz = to_camera(world, pose[0] + c * lx - s * ly, pose[1] + s * lx + c * ly, z)
    if qx <= 1.0:
        return lens[LN_CU], lens[LN_CV], 0.0
    return (lens[LN_CU] - lens[LN_FU] * qy / qx, lens[LN_CV] - lens[LN_FV] * qz / qx,
            lens[LN_FU] * radius / math.sqrt(qx * qx + qy * qy + qz * qz))


@njit(cache=True)
def _ball(out, world, believed, pose, ball, lens, robots, trig, observer, box, noise, misc,
          u, g):
    r = misc[M_BALL_R]
    lx, ly = _local(pose, ball[0], ball[1])
    dist = math.hypot(lx, ly)
    seen = False
    if dist <= noise[N_RANGE] and sighted(world, ball[0], ball[1], ball[2], lens, robots,
                                          trig, observer, -1, box):
        sx, sy = -(ball[1] - world[1, 3]), ball[0] - world[0, 3]
        norm = math.hypot(sx, sy) + 1e-9
        sx, sy = r * sx / norm, r * sy / norm
        count = 1
        for ox, oy, oz in ((sx, sy, 0.0), (-sx, -sy, 0.0), (0.0, 0.0, r), (0.0, 0.0, -r)):
            count += sighted(world, ball[0] + ox, ball[1] + oy, ball[2] + oz, lens, robots,
                             trig, observer, -1, box)
        seen = detected(dist, count / 5.0, noise, misc[M_PARTIAL], u[U_BALL])
    if seen:
        bx, by = believed_ground(world, believed, ball[0], ball[1], ball[2])
        lx, ly = _local(pose, bx, by)
        d, b, x, y = noisy_polar(lx, ly, noise, g[G_BALL], g[G_BALL + 1])
    elif u[U_GHOST] < misc[M_GHOST]:
        yaw = math.atan2(world[1, 0], world[0, 0]) - pose[2]
        b = yaw + (u[U_GHOST + 1] - 0.5) * 2.0 * math.atan(lens[LN_TAN_H])
        b = math.atan2(math.sin(b), math.cos(b))
        d = 200.0 + u[U_GHOST + 2] * (noise[N_RANGE] - 200.0)
        x, y = d * math.cos(b), d * math.sin(b)
        seen = True
    if seen:
        cu, cv, rad = _image(world, pose, x, y, ball[2], r, lens)
        out[0], out[1], out[2], out[3], out[4] = 1.0, d, b, x, y
        out[5], out[6], out[7] = cu, cv, rad


@njit(cache=True)
def _beacons(out, world, pose, beacons, lens, robots, trig, observer, box, noise, misc, u, g):
    radius = misc[M_BEACON_R]
    mid_z = 0.5 * (BAND_Z[0, 0] + BAND_Z[1, -1])
    reach = math.hypot(radius, BAND_Z[1, -1] - mid_z) + 1.0
    for i in range(beacons.shape[0]):
        bx, by = beacons[i, 0], beacons[i, 1]
        lx, ly = _local(pose, bx, by)
        dist = math.hypot(lx, ly)
        if dist > noise[N_RANGE]:
            continue
        if not may_be_in_image(world, bx, by, mid_z, reach, lens):
            continue
        sx, sy = -(by - world[1, 3]), bx - world[0, 3]
        norm = math.hypot(sx, sy) + 1e-9
        sx, sy = radius * sx / norm, radius * sy / norm
        bottom = top = 0
        for zi in range(BAND_Z.shape[1]):
            for side in range(-1, 2):
                bottom += sighted(world, bx + side * sx, by + side * sy, BAND_Z[0, zi], lens,
                                  robots, trig, observer, -1, box)
                top += sighted(world, bx + side * sx, by + side * sy, BAND_Z[1, zi], lens,
                               robots, trig, observer, -1, box)
        if bottom == 0 or top == 0:
            continue
        if detected(dist, (bottom + top) / (3.0 * BAND_Z.size), noise, misc[M_PARTIAL],
                    u[U_BEACON + i]):
            d, b, _, _ = noisy_polar(lx, ly, noise, g[G_BEACON + 2 * i],
                                     g[G_BEACON + 2 * i + 1])
            out[i, 0], out[i, 1], out[i, 2] = 1.0, d, b


@njit(cache=True)
def _post_counts(world, posts, lens, robots, trig, observer, box, misc) -> np.ndarray:
    counts = np.zeros(posts.shape[0])
    height = misc[M_GOAL_HEIGHT]
    for j in range(posts.shape[0]):
        if not may_be_in_image(world, posts[j, 0], posts[j, 1], 0.5 * height,
                               0.5 * height + 1.0, lens):
            continue
        for f in POST_Z_FRACTIONS:
            counts[j] += sighted(world, posts[j, 0], posts[j, 1], f * misc[M_GOAL_HEIGHT],
                                 lens, robots, trig, observer, -1, box)
    return counts


@njit(cache=True)
def _posts(out, counts, world, pose, posts, lens, noise, misc, u, g):
    """Posts come in (left, right) pairs per goal; side -1 when the image cannot tell: the
    other post is not in view and neither is the goal colour just inside this one."""
    for j in range(posts.shape[0]):
        px, py = posts[j, 0], posts[j, 1]
        lx, ly = _local(pose, px, py)
        dist = math.hypot(lx, ly)
        if counts[j] == 0 or dist > noise[N_RANGE]:
            continue
        if not detected(dist, counts[j] / POST_Z_FRACTIONS.size, noise, misc[M_PARTIAL],
                        u[U_POST + j]):
            continue
        mate = j + 1 if j % 2 == 0 else j - 1
        known = counts[mate] > 0
        for f in POST_Z_FRACTIONS:
            qx, qy, qz = to_camera(world, px, py - math.copysign(misc[M_POST_PROBE], py),
                                   f * misc[M_GOAL_HEIGHT])
            known = known or in_image(qx, qy, qz, lens)
        d, b, _, _ = noisy_polar(lx, ly, noise, g[G_POST + 2 * j], g[G_POST + 2 * j + 1])
        out[j, 0], out[j, 1], out[j, 2], out[j, 3] = 1.0, j % 2 if known else -1, d, b


@njit(cache=True)
def _goals(out, counts, world, pose, goal_x, lens, robots, trig, observer, box, noise, misc,
           u, g):
    half, height = misc[M_GOAL_HALF], misc[M_GOAL_HEIGHT]
    for k in range(goal_x.shape[0]):
        if not may_be_in_image(world, goal_x[k], 0.0, 0.5 * height, math.hypot(half, height)
                               + 1.0, lens):
            continue
        y_min, y_max, b_min, b_max, count = 1e9, -1e9, 1e9, -1e9, 0
        for i in range(GOAL_SAMPLES):
            y = -half + 2.0 * half * i / (GOAL_SAMPLES - 1)
            for f in GOAL_Z_FRACTIONS:
                if sighted(world, goal_x[k], y, f * height, lens, robots, trig, observer, -1,
                           box):
                    lx, ly = _local(pose, goal_x[k], y)
                    b = math.atan2(ly, lx)
                    y_min, y_max = min(y_min, y), max(y_max, y)
                    b_min, b_max = min(b_min, b), max(b_max, b)
                    count += 1
        if count == 0:
            continue
        lx, ly = _local(pose, goal_x[k], 0.5 * (y_min + y_max))
        dist = math.hypot(lx, ly)
        fraction = count / (GOAL_SAMPLES * GOAL_Z_FRACTIONS.size)
        if dist > noise[N_RANGE] or not detected(dist, fraction, noise, misc[M_PARTIAL],
                                                 u[U_GOAL + k]):
            continue
        d, b, _, _ = noisy_polar(lx, ly, noise, g[G_GOAL + 2 * k], g[G_GOAL + 2 * k + 1])
        shift = b - math.atan2(ly, lx)
        complete = counts[2 * k] > 0 and counts[2 * k + 1] > 0
        out[k, 0], out[k, 1], out[k, 2] = 1.0, d, b
        out[k, 3], out[k, 4], out[k, 5] = b_max + shift, b_min + shift, 1.0 if complete else 0.0


@njit(cache=True)
def _hesse(x1: float, y1: float, x2: float, y2: float) -> tuple[float, float]:
    """(theta, rho >= 0) of the infinite line through two points."""
    nx, ny = -(y2 - y1), x2 - x1
    norm = math.hypot(nx, ny) + 1e-12
    nx, ny = nx / norm, ny / norm
    rho = nx * x1 + ny * y1
    if rho < 0.0:
        nx, ny, rho = -nx, -ny, -rho
    return math.atan2(ny, nx), rho


@njit(cache=True)
def _lines(out, world, believed, pose, lines, lens, robots, trig, observer, box, noise, misc,
           u, g):
    """Each field line's longest piece in the visible ground polygon, in range and not in a
    robot's shadow."""
    planes = ground_half_planes(world, lens)
    for i in range(lines.shape[0]):
        x1, y1, x2, y2 = lines[i, 0], lines[i, 1], lines[i, 2], lines[i, 3]
        t0, t1 = clip_segment(x1, y1, x2, y2, planes, pose[0], pose[1], noise[N_RANGE])
        if t0 < t1:
            t0, t1 = longest_unshadowed(x1, y1, x2, y2, t0, t1, world[0, 3], world[1, 3],
                                        robots, trig, observer, box)
        length = (t1 - t0) * math.hypot(x2 - x1, y2 - y1)
        if length < misc[M_MIN_LINE]:
            continue
        ax, ay = _local(pose, *believed_ground(world, believed, x1 + t0 * (x2 - x1),
                                               y1 + t0 * (y2 - y1), 0.0))
        bx, by = _local(pose, *believed_ground(world, believed, x1 + t1 * (x2 - x1),
                                               y1 + t1 * (y2 - y1), 0.0))
        if not detected(math.hypot(0.5 * (ax + bx), 0.5 * (ay + by)), 1.0, noise,
                        misc[M_PARTIAL], u[U_LINE + i]):
            continue
        o = G_LINE + 4 * i
        _, _, ax, ay = noisy_polar(ax, ay, noise, g[o], g[o + 1])
        _, _, bx, by = noisy_polar(bx, by, noise, g[o + 2], g[o + 3])
        theta, rho = _hesse(ax, ay, bx, by)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3], out[i, 4] = 1.0, ax, ay, bx, by
        out[i, 5], out[i, 6] = theta, rho


@njit(cache=True)
def _robots(out, world, pose, robots, lens, trig, observer, box, noise, misc, u, g, n_lines):
    uo, go = U_LINE + n_lines, G_LINE + 4 * n_lines
    for k in range(robots.shape[0]):
        if k == observer:
            continue
        lx, ly = _local(pose, robots[k, 0], robots[k, 1])
        dist = math.hypot(lx, ly)
        if dist > noise[N_RANGE]:
            continue
        if not may_be_in_image(world, robots[k, 0], robots[k, 1], 0.5 * box[2],
                               math.hypot(0.5 * box[0], 0.5 * box[2]) + 1.0, lens):
            continue
        count = 0
        for j in range(ROBOT_Z_FRACTIONS.size):
            along = ROBOT_X_FRACTIONS[j] * box[0]
            count += sighted(world, robots[k, 0] + along * trig[k, 0],
                             robots[k, 1] + along * trig[k, 1], ROBOT_Z_FRACTIONS[j] * box[2],
                             lens, robots, trig, observer, k, box)
        if count == 0 or not detected(dist, count / ROBOT_Z_FRACTIONS.size, noise,
                                      misc[M_PARTIAL], u[uo + k]):
            continue
        d, b, x, y = noisy_polar(lx, ly, noise, g[go + 2 * k], g[go + 2 * k + 1])
        out[k, 0], out[k, 1], out[k, 2], out[k, 3], out[k, 4] = 1.0, d, b, x, y


@njit(cache=True)
def _box_reach(box: np.ndarray) -> float:
    """Radius of a sphere about a body box's centre that holds the box, with 1 mm to spare."""
    return math.sqrt((0.5 * box[0]) ** 2 + (0.5 * box[1]) ** 2 + (0.5 * box[2]) ** 2) + 1.0


def table_rows(n_beacons: int, n_posts: int, n_goals: int, n_lines: int,
               n_robots: int) -> tuple[int, ...]:
    """First row of each kind in the percept table: ball, beacons, posts, goals, lines,
    robots, and the total row count."""
    starts = [0, 1]
    for count in (n_beacons, n_posts, n_goals, n_lines, n_robots):
        starts.append(starts[-1] + count)
    return tuple(starts)


@njit(cache=True)
def observe(x: float, y: float, theta: float, tilt: float, pan: float, nod: float,
            ball_x: float, ball_y: float, ball_z: float, robots: np.ndarray, observer: int,
            chain: np.ndarray, belief: np.ndarray, lens: np.ndarray, beacons: np.ndarray, posts: np.ndarray,
            goal_x: np.ndarray, lines: np.ndarray, box: np.ndarray, noise: np.ndarray,
            misc: np.ndarray, u: np.ndarray, g: np.ndarray, out: np.ndarray,
            ball_only: bool = False) -> int:
    """The objects perceived by the robot at global pose (x, y, theta) with head angles
    (tilt, pan, nod): their count n, and their rows at the top of `out`; with `ball_only`
    the ball and the robots only (what an observer that reads only its ball needs: a
    robot may be taken for the ball, `oracle_confusion`), the same rows of them.

    `out` has a row for every object (rows as in `table_rows`, ROW_WIDTH columns); the first
    n rows on return are the perceived ones, column 0 their object row. Ball: row, distance,
    bearing, x, y, u, v, radius px; beacon: row, distance, bearing; post: row, side (0 left,
    1 right, -1 unknown), distance, bearing; goal: row, distance, bearing, left, right,
    complete; line: row, x1, y1, x2, y2, theta, rho; robot: row, distance, bearing, x, y.
    `chain` is the true head chain (the body as it sways), `belief` the one the robot
    believes (its stance and the sway its walk phase tells, `spqr.sim.sway`): ball and line
    points are where the believed camera puts what the true one sees.
    """
    pose = np.array((x, y, theta))
    ball = np.array((ball_x, ball_y, ball_z))
    world = camera_in_world(x, y, theta, tilt, pan, nod, chain)
    believed = camera_in_world(x, y, theta, tilt, pan, nod, belief)
    n = robots.shape[0]
    trig = np.empty((n, 3))
    for k in range(n):
        trig[k, 0], trig[k, 1] = math.cos(robots[k, 2]), math.sin(robots[k, 2])
        trig[k, 2] = 1.0 if in_view_cone(world, robots[k, 0], robots[k, 1], 0.5 * box[2],
                                         _box_reach(box), lens) else 0.0
    out[:, :] = 0.0
    r0 = 1 + beacons.shape[0] + posts.shape[0] + goal_x.shape[0] + lines.shape[0]
    _ball(out[0], world, believed, pose, ball, lens, robots, trig, observer, box,
          noise[K_BALL], misc, u, g)
    if not ball_only:
        _landmarks_and_lines(out, world, believed, pose, beacons, posts, goal_x, lines, lens,
                             robots, trig, observer, box, noise, misc, u, g)
    _robots(out[r0:r0 + n], world, pose, robots, lens, trig, observer, box, noise[K_ROBOT],
            misc, u, g, lines.shape[0])
    return compact(out)


@njit(cache=True)
def _landmarks_and_lines(out, world, believed, pose, beacons, posts, goal_x, lines, lens,
                         robots, trig, observer, box, noise, misc, u, g) -> None:
    """`observe`'s beacon, post, goal and line rows."""
    b0 = 1
    p0 = b0 + beacons.shape[0]
    g0 = p0 + posts.shape[0]
    l0 = g0 + goal_x.shape[0]
    r0 = l0 + lines.shape[0]
    _beacons(out[b0:p0], world, pose, beacons, lens, robots, trig, observer, box,
             noise[K_BEACON], misc, u, g)
    counts = _post_counts(world, posts, lens, robots, trig, observer, box, misc)
    _posts(out[p0:g0], counts, world, pose, posts, lens, noise[K_GOAL], misc, u, g)
    _goals(out[g0:l0], counts, world, pose, goal_x, lens, robots, trig, observer, box,
           noise[K_GOAL], misc, u, g)
    _lines(out[l0:r0], world, believed, pose, lines, lens, robots, trig, observer, box,
           noise[K_LINE], misc, u, g)


@njit(cache=True)
def observe_team(observers: np.ndarray, heads: np.ndarray, ball_x: float, ball_y: float,
                 ball_z: float, robots: np.ndarray, sway: np.ndarray, believed: np.ndarray,
                 stance: np.ndarray, lens: np.ndarray,
                 beacons: np.ndarray, posts: np.ndarray, goal_x: np.ndarray,
                 lines: np.ndarray, box: np.ndarray, noise: np.ndarray, misc: np.ndarray,
                 u: np.ndarray, g: np.ndarray, out: np.ndarray, seen: np.ndarray,
                 ball_only: np.ndarray) -> None:
    """`observe` for each robot row observers[m] with heads[m] (tilt, pan, nod), its body
    swaying by sway[m] (pitch, roll, height offsets from `stance`: its true head chain)
    while it believes in believed[m] (the same offsets, of the chain it projects through),
    draws u[m] and g[m], into out[m], its ball and robots only where ball_only[m]; seen[m]
    receives its count of perceived rows."""
    chain, belief = np.empty_like(stance), np.empty_like(stance)
    for m in range(observers.shape[0]):
        k = observers[m]
        swayed_chain(stance, sway[m], chain)
        swayed_chain(stance, believed[m], belief)
        seen[m] = observe(robots[k, 0], robots[k, 1], robots[k, 2], heads[m, 0], heads[m, 1],
                          heads[m, 2], ball_x, ball_y, ball_z, robots, k, chain, belief,
                          lens,
                          beacons, posts, goal_x, lines, box, noise, misc, u[m], g[m], out[m],
                          ball_only[m])


@njit(cache=True)
def tail_draws(g: np.ndarray, o: np.ndarray, share: np.ndarray, scale: np.ndarray) -> None:
    """g[m, j] scaled by scale[j] where o[m, j] < share[j]: the normal draws that fall in
    their kind's outlier share become tail draws (`PerceptNoise.outlier_*`)."""
    for m in range(g.shape[0]):
        for j in range(g.shape[1]):
            if o[m, j] < share[j]:
                g[m, j] *= scale[j]


@njit(cache=True)
def compact(out: np.ndarray) -> int:
    """Move the rows flagged seen (column 0) to the top, in order, tagged with their row."""
    n = 0
    for i in range(out.shape[0]):
        if out[i, 0] != 0.0:
            out[n, 1:] = out[i, 1:]
            out[n, 0] = i
            n += 1
    return n
