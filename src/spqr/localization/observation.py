"""Observation models: how likely this frame's percepts are from each particle's pose.

Markers (beacons, goal posts, whole goals) compare bearing and, when given, log-distance:
    l = exp(-db^2 / 2 sb^2) * exp(-log(d_meas / d_exp)^2 / 2 sd^2)
(the seed's eq. 1 and 2, with the distance error relative to the distance). Lines compare the
observed (theta, rho) with each field line seen from the particle (eq. 3), the best matching
line whose extent the observed segment lies on. Each observation's likelihood is floored at
`outlier` (a misread must not kill the right particles) and all are multiplied (eq. 4).
A marker's distance term has a floor of its own, `distance_outlier`: camera perception
misreads a landmark's distance (a beacon cut by the image border, a goal post half hidden)
far more often than its bearing, and a bearing that fits still says where the robot is.

Percept arrays (built by `spqr.localization.percepts`):
  marks (K, 8): group, landmark x, y (team frame), distance (0: none), bearing, bearing
      sigma, distance sigma (0: no distance term), prior cost (-log of the alternative's
      odds). Consecutive rows of one group are alternatives (a post whose side is unknown,
      or whose side perception may have swapped): the best of them, prior cost added, counts.
  lines (S, 6): theta, rho of the observed line, its segment's midpoint x, y (robot frame),
      and the theta and rho sigmas of this line (a short or far segment is less certain).
  field lines (F, 7): nx, ny, c, ax, ay, bx, by as in `FieldMap.lines`.
  model (4,): line gate (mm), outlier floor, distance outlier floor, line range floor (mm).

A line's rho error is relative: the walk's sway pitches the camera the robot projects
through, and a pitch error moves a ground line by ~rho^2 x pitch / camera height (1 / rho is
off by a constant; the roll sway does the same across the view), so the residual is scaled
by (rho_obs + floor) / (rho_exp + floor): a particle that expects the line farther than seen
is penalised less than one that expects it nearer by as much (range floor 0: the absolute
residual). The absolute residual makes the
likelihood peak at the mode of the skewed rho errors, nearer than the line: a bias towards
the lines the robot faces.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

M_GATE, M_OUTLIER, M_DISTANCE_OUTLIER, M_RANGE_FLOOR = range(4)


TWO_PI = 2.0 * math.pi
OFF_CARPET = 0.01  # the likelihood factor of a pose off the carpet


@njit(cache=True, inline="always")
def _wrap(a: float) -> float:
    """To [-pi, pi): cheaper than atan2(sin, cos), and exact enough for a squared error."""
    return a - TWO_PI * math.floor((a + math.pi) / TWO_PI)


@njit(cache=True)
def _mark_cost(x: float, y: float, th: float, marks: np.ndarray, k: int, floor: float) -> float:
    """-log of marker row k's likelihood from pose (x, y, th) before the outlier floor:
    half the squared normalised bearing error, the alternative's prior cost and the
    distance term's -log (floored at `floor`). Reads the row in place (a row view costs a
    reference count per call)."""
    dx, dy = marks[k, 1] - x, marks[k, 2] - y
    db = _wrap(marks[k, 4] - (math.atan2(dy, dx) - th)) / marks[k, 5]
    cost = 0.5 * db * db + marks[k, 7]
    if marks[k, 6] > 0.0 and marks[k, 3] > 0.0:
        expected = max(math.hypot(dx, dy), 1.0)
        dd = math.log(marks[k, 3] / expected) / marks[k, 6]
        cost += _floored(0.5 * dd * dd, floor)
    return cost


@njit(cache=True, inline="always")
def _floored(cost: float, floor: float) -> float:
    """-log(floor + (1 - floor) exp(-cost)): a cost that a mixture with an outlier term
    bounds (floor 0: the cost itself)."""
    if floor <= 0.0:
        return cost
    return -math.log(floor + (1.0 - floor) * math.exp(-cost))


@njit(cache=True)
def _line_cost(x: float, y: float, th: float, c: float, s: float, lines: np.ndarray, m: int,
               field: np.ndarray, field_angle: np.ndarray, field_length: np.ndarray,
               model: np.ndarray) -> float:
    """Smallest half squared error of observed line m over the field lines it may be (rows
    read in place, as `_mark_cost`)."""
    best, floor = math.inf, model[M_RANGE_FLOOR]
    seen_theta, seen_rho = lines[m, 0], lines[m, 1]
    theta_sigma, rho_sigma = lines[m, 4], lines[m, 5]
    mx = x + c * lines[m, 2] - s * lines[m, 3]  # observed midpoint in the team frame
    my = y + s * lines[m, 2] + c * lines[m, 3]
    for j in range(field.shape[0]):
        ax, ay = field[j, 3], field[j, 4]
        ux, uy = field[j, 5] - ax, field[j, 6] - ay
        length = field_length[j]
        t = ((mx - ax) * ux + (my - ay) * uy) / length
        if t < -model[M_GATE] or t > length + model[M_GATE]:
            continue
        # the field line in the robot frame: normal R^T n (angle turned by -th), c - n.t
        theta = field_angle[j] - th
        rho = field[j, 2] - (field[j, 0] * x + field[j, 1] * y)
        for sign in (1.0, -1.0):  # (theta, rho) and (theta + pi, -rho) are one line
            dt = _wrap(seen_theta - theta - (0.0 if sign > 0.0 else math.pi)) / theta_sigma
            dr = (seen_rho - sign * rho) / rho_sigma
            if floor > 0.0:
                dr *= (seen_rho + floor) / (max(sign * rho, 0.0) + floor)
            cost = 0.5 * (dt * dt + dr * dr)
            if cost < best:
                best = cost
    return best


@njit(cache=True)
def likelihoods(px: np.ndarray, py: np.ndarray, pth: np.ndarray, marks: np.ndarray,
                lines: np.ndarray, field: np.ndarray, model: np.ndarray,
                out: np.ndarray) -> None:
    """out[i] = likelihood of all the percepts from particle i (product of floored terms)."""
    floor, distance_floor = model[M_OUTLIER], model[M_DISTANCE_OUTLIER]
    field_angle = np.arctan2(field[:, 1], field[:, 0])
    field_length = np.empty(field.shape[0])  # each segment's length, once a call
    for j in range(field.shape[0]):
        field_length[j] = math.hypot(field[j, 5] - field[j, 3], field[j, 6] - field[j, 4])
    for i in range(px.shape[0]):
        x, y, th = px[i], py[i], pth[i]
        c = s = 0.0
        if lines.shape[0]:  # the lines' midpoints turn with the particle
            c, s = math.cos(th), math.sin(th)
        total = 1.0
        k = 0
        while k < marks.shape[0]:
            group, best = marks[k, 0], math.inf
            while k < marks.shape[0] and marks[k, 0] == group:
                best = min(best, _mark_cost(x, y, th, marks, k, distance_floor))
                k += 1
            total *= floor + (1.0 - floor) * math.exp(-best)
        for m in range(lines.shape[0]):
            total *= floor + (1.0 - floor) * math.exp(-_line_cost(x, y, th, c, s, lines, m, field,
                                                                 field_angle, field_length,
                                                                 model))
        out[i] = total


@njit(cache=True)
def off_carpet(px: np.ndarray, py: np.ndarray, half_x: float, half_y: float,
               likely: np.ndarray) -> None:
    """In place: the likelihood of a particle off the carpet (|x| > half_x or |y| > half_y)
    times OFF_CARPET; the robot is never far off it."""
    for i in range(px.shape[0]):
        if abs(px[i]) > half_x or abs(py[i]) > half_y:
            likely[i] *= OFF_CARPET


def likelihoods_reference(px: np.ndarray, py: np.ndarray, pth: np.ndarray, marks: np.ndarray,
                          lines: np.ndarray, field: np.ndarray, model: np.ndarray) -> np.ndarray:
    """The same model in plain numpy, vectorised over particles: the kernel's reference."""
    floor, distance_floor = model[M_OUTLIER], model[M_DISTANCE_OUTLIER]
    range_floor = model[M_RANGE_FLOOR]
    total = np.ones(len(px))
    for group in np.unique(marks[:, 0]) if len(marks) else ():
        best = np.full(len(px), np.inf)
        for row in marks[marks[:, 0] == group]:
            dx, dy = row[1] - px, row[2] - py
            db = np.angle(np.exp(1j * (row[4] - (np.arctan2(dy, dx) - pth)))) / row[5]
            cost = 0.5 * db**2 + row[7]
            if row[6] > 0.0 and row[3] > 0.0:
                dd = np.log(row[3] / np.maximum(np.hypot(dx, dy), 1.0)) / row[6]
                cost = cost + (0.5 * dd**2 if distance_floor <= 0.0 else -np.log(
                    distance_floor + (1.0 - distance_floor) * np.exp(-0.5 * dd**2)))
            best = np.minimum(best, cost)
        total *= floor + (1.0 - floor) * np.exp(-best)
    c, s = np.cos(pth), np.sin(pth)
    for obs in lines:
        mx, my = px + c * obs[2] - s * obs[3], py + s * obs[2] + c * obs[3]
        best = np.full(len(px), np.inf)
        for nx, ny, cst, ax, ay, bx, by in field:
            ux, uy = bx - ax, by - ay
            length = np.hypot(ux, uy)
            t = ((mx - ax) * ux + (my - ay) * uy) / length
            gated = (t >= -model[M_GATE]) & (t <= length + model[M_GATE])
            theta = np.arctan2(-s * nx + c * ny, c * nx + s * ny)
            rho = cst - (nx * px + ny * py)
            for sign, turn in ((1.0, 0.0), (-1.0, np.pi)):
                dt = np.angle(np.exp(1j * (obs[0] - theta - turn))) / obs[4]
                dr = (obs[1] - sign * rho) / obs[5]
                if range_floor > 0.0:
                    dr = dr * (obs[1] + range_floor) / (np.maximum(sign * rho, 0.0) + range_floor)
                cost = 0.5 * (dt**2 + dr**2)
                best = np.where(gated, np.minimum(best, cost), best)
        total *= floor + (1.0 - floor) * np.exp(-best)
    return total
