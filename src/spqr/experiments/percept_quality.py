"""How well each robot saw the ball during play, for the match summary: ball recall and false
balls per minute, against the simulator's truth.

Every `SAMPLE_EVERY`-th cognition frame of play, for each robot on the field: the ball is *in
view* when part of the sphere lies inside the view pyramid of the robot's true camera (its
body's sway applied, as the renderer draws it; occlusion by robots not counted): a ball cut
by the image border, its centre outside the frame, is found by its visible arc
(`spqr.perception.ball`), and counting only centres in the frame made those right percepts
false (30-55 % of the false balls of a camera match, issue 13); likewise a ball at the chin,
its centre 130-230 mm from the body's and nearer the lens than its own radius, fills the
image, and the image disc of radius f R / depth this used to test called it out of view (86 %
of the false balls of two camera matches, issue 18). A ball percept is *right* when the ball
is in view and the percept lies within `GATE` of it (the gate of `spqr perception eval`) or
within `NEAR` mm of it (at the chin 5 deg are 12-20 mm), else *false*. Recall = right / in
view; false balls per minute = false percepts per minute of play (one per sampled frame,
scaled by the sampling).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.experiments.schedule import FRAMES_PER_SECOND
from spqr.field import FIELD, ROBOT, Pose2D
from spqr.perception.object_metrics import GATE
from spqr.representations.percepts import BallPercept
from spqr.sim.visibility import (
    LN_TAN_H,
    LN_TAN_V,
    camera_in_world,
    chain_array,
    lens_array,
    swayed_chains,
    to_camera,
)

SAMPLE_EVERY = 5
"""Frames between two samples (6 Hz), when every robot on the field is sampled."""
NEAR = 2 * FIELD.ball_radius
"""A percept placed this near the true ball (mm, a ball's diameter) is right whatever its
bearing."""
STANCE, LENS = chain_array(ROBOT), lens_array(ROBOT, 0.0)  # the true camera, standing


class BallQuality:
    """Per-robot counts of sampled frames, balls in view, right and false ball percepts."""

    def __init__(self, robots: int) -> None:
        self.sampled = np.zeros(robots, dtype=np.int64)
        self.in_view = np.zeros(robots, dtype=np.int64)
        self.right = np.zeros(robots, dtype=np.int64)
        self.false = np.zeros(robots, dtype=np.int64)

    @staticmethod
    def samples(frame: int) -> bool:
        return frame % SAMPLE_EVERY == 0

    def observe(self, i: int, body: tuple[float, float, float], head: tuple[float, float, float],
                ball: tuple[float, float], percept: BallPercept) -> None:
        """Robot i at true global `body` with joint angles `head`, the true ball at `ball`
        (global mm) when the image was taken, and what it perceived."""
        self.observe_team([i], np.array([body], float), np.array([head], float), ball,
                          [percept])

    def observe_team(self, robots: list[int], bodies: np.ndarray, heads: np.ndarray,
                     ball: tuple[float, float], percepts: list[BallPercept],
                     sway: np.ndarray | None = None) -> None:
        """`observe` for several robots of one frame: robots[m] at bodies[m] (x, y, theta)
        with heads[m] (tilt, pan, nod) and its body swaying by sway[m] (pitch, roll, height
        offsets from the stance, `spqr.sim.sway`; default none), its view of the ball tested
        in one compiled call."""
        chains = (np.repeat(STANCE[None, :], len(robots), axis=0) if sway is None
                  else swayed_chains(STANCE, np.asarray(sway, float)))
        visible = balls_in_view(np.ascontiguousarray(bodies, float),
                                np.ascontiguousarray(heads, float), float(ball[0]),
                                float(ball[1]), FIELD.ball_radius, chains, LENS)
        for i, (x, y, theta), seen, percept in zip(robots, bodies.tolist(), visible.tolist(),
                                                   percepts, strict=True):
            self.sampled[i] += 1
            self.in_view[i] += seen
            if not percept.seen:
                continue
            lx, ly = Pose2D(x, y, theta).to_local(*ball)
            if seen and right(lx, ly, percept):
                self.right[i] += 1
            else:
                self.false[i] += 1

    def recall(self, i: int) -> float | None:
        return round(float(self.right[i] / self.in_view[i]), 3) if self.in_view[i] else None

    def false_per_minute(self, i: int) -> float | None:
        if not self.sampled[i]:
            return None
        minutes = self.sampled[i] * SAMPLE_EVERY / FRAMES_PER_SECOND / 60.0
        return round(float(self.false[i] * SAMPLE_EVERY / minutes), 2)


@njit(cache=True)
def balls_in_view(bodies: np.ndarray, heads: np.ndarray, ball_x: float, ball_y: float,
                  radius: float, chains: np.ndarray, lens: np.ndarray) -> np.ndarray:
    """Per robot m (body x, y, theta, head tilt, pan, nod, head chain `chains[m]`), whether
    the ball at (ball_x, ball_y) on the ground reaches into its camera's view pyramid (a lens
    inside the ball, which the simulator's head can reach, sees nothing of it: the renderer
    draws none)."""
    out = np.zeros(bodies.shape[0], np.bool_)
    for m in range(bodies.shape[0]):
        camera = camera_in_world(bodies[m, 0], bodies[m, 1], bodies[m, 2], heads[m, 0],
                                 heads[m, 1], heads[m, 2], chains[m])
        depth, side, up = to_camera(camera, ball_x, ball_y, radius)
        outside = depth * depth + side * side + up * up > radius * radius  # the lens
        out[m] = outside and pyramid_distance(depth, side, up, lens[LN_TAN_H],
                                              lens[LN_TAN_V]) < radius
    return out


@njit(cache=True)
def pyramid_distance(d: float, s: float, t: float, tan_h: float, tan_v: float) -> float:
    """Distance (mm) from the point (d, s, t) (camera frame: depth, left, up) to the view
    pyramid |s| <= tan_h d, |t| <= tan_v d: 0 inside, else to the nearest of its four faces,
    four edges and apex whose nearest point lies on the pyramid (it is convex)."""
    normals = np.array([[tan_h, -1.0, 0.0], [tan_h, 1.0, 0.0],
                        [tan_v, 0.0, -1.0], [tan_v, 0.0, 1.0]])
    for k in range(4):
        normals[k] /= math.sqrt(normals[k, 0] ** 2 + normals[k, 1] ** 2 + normals[k, 2] ** 2)
    signed = normals[:, 0] * d + normals[:, 1] * s + normals[:, 2] * t
    if signed.min() >= 0.0:
        return 0.0
    best = math.sqrt(d * d + s * s + t * t)  # the apex
    for k in range(4):
        if signed[k] >= 0.0:
            continue
        qd, qs, qt = d - signed[k] * normals[k, 0], s - signed[k] * normals[k, 1], \
            t - signed[k] * normals[k, 2]
        if (normals[:, 0] * qd + normals[:, 1] * qs + normals[:, 2] * qt).min() >= -1e-9:
            best = min(best, -signed[k])
    for es in (tan_h, -tan_h):
        for et in (tan_v, -tan_v):
            norm = math.sqrt(1.0 + es * es + et * et)
            along = (d + s * es + t * et) / norm
            if along > 0.0:
                best = min(best, math.sqrt(max(d * d + s * s + t * t - along * along, 0.0)))
    return best


def right(lx: float, ly: float, percept: BallPercept) -> bool:
    """The percept names the true ball at (lx, ly) (robot frame, mm): within GATE of it, or
    placed within NEAR of it."""
    px, py = (percept.distance * math.cos(percept.bearing),
              percept.distance * math.sin(percept.bearing))
    return (within_gate(math.hypot(lx, ly), math.atan2(ly, lx), percept)
            or math.hypot(px - lx, py - ly) <= NEAR)


def within_gate(distance: float, bearing: float, percept: BallPercept) -> bool:
    """The percept within GATE of the true ball (bearing, relative distance)."""
    if abs(math.remainder(percept.bearing - bearing, math.tau)) > GATE[0]:
        return False
    return distance > 0 and abs(percept.distance / distance - 1.0) <= GATE[1]
