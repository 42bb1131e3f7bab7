"""How well each robot saw the ball during play, for the match summary: ball recall and false
balls per minute, against the simulator's truth.

Every `SAMPLE_EVERY`-th cognition frame of play, for each robot on the field: the ball is *in
view* when part of it projects into the image of the robot's true camera pose (in front of
the lens, its image disc overlapping the 208 x 160 frame; occlusion by robots not counted): a
ball cut by the image border, its centre outside the frame, is found by its visible arc
(`spqr.perception.ball`), and counting only centres in the frame made those right percepts
false (30-55 % of the false balls of a camera match, issue 13); a ball percept is
*right* when the ball is in view and the percept lies within `GATE` of it (the gate of
`spqr perception eval`), else *false*. Recall = right / in view; false balls per minute =
false percepts per minute of play (one per sampled frame, scaled by the sampling).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.experiments.schedule import FRAMES_PER_SECOND
from spqr.field import FIELD, ROBOT, Pose2D
from spqr.field.camera import CameraIntrinsics
from spqr.perception.object_metrics import GATE
from spqr.representations.percepts import BallPercept
from spqr.sim.visibility import (
    LN_CU,
    LN_CV,
    LN_FU,
    LN_FV,
    camera_in_world,
    chain_array,
    lens_array,
    to_camera,
)

SAMPLE_EVERY = 5
"""Frames between two samples (6 Hz), when every robot on the field is sampled."""
INTRINSICS = CameraIntrinsics.of()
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
                     ball: tuple[float, float], percepts: list[BallPercept]) -> None:
        """`observe` for several robots of one frame: robots[m] at bodies[m] (x, y, theta)
        with heads[m] (tilt, pan, nod), its view of the ball projected in one compiled call."""
        visible = balls_in_view(np.ascontiguousarray(bodies, float),
                                np.ascontiguousarray(heads, float), float(ball[0]),
                                float(ball[1]), FIELD.ball_radius, STANCE, LENS,
                                float(INTRINSICS.width), float(INTRINSICS.height))
        for i, (x, y, theta), seen, percept in zip(robots, bodies.tolist(), visible.tolist(),
                                                   percepts, strict=True):
            self.sampled[i] += 1
            self.in_view[i] += seen
            if not percept.seen:
                continue
            lx, ly = Pose2D(x, y, theta).to_local(*ball)
            if seen and within_gate(math.hypot(lx, ly), math.atan2(ly, lx), percept):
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
                  radius: float, chain: np.ndarray, lens: np.ndarray, width: float,
                  height: float) -> np.ndarray:
    """Per robot m (body x, y, theta, head tilt, pan, nod), whether the ball at (ball_x,
    ball_y) on the ground is in front of its camera (stance `chain`) and its image disc
    (radius f R / depth px) overlaps the width x height frame."""
    out = np.zeros(bodies.shape[0], np.bool_)
    for m in range(bodies.shape[0]):
        camera = camera_in_world(bodies[m, 0], bodies[m, 1], bodies[m, 2], heads[m, 0],
                                 heads[m, 1], heads[m, 2], chain)
        depth, side, up = to_camera(camera, ball_x, ball_y, radius)
        if depth <= radius:
            continue
        u = lens[LN_CU] - lens[LN_FU] * side / depth
        v = lens[LN_CV] - lens[LN_FV] * up / depth
        disc = lens[LN_FU] * radius / depth
        du, dv = max(0.0, -u, u - width), max(0.0, -v, v - height)
        out[m] = du * du + dv * dv < disc * disc
    return out


def within_gate(distance: float, bearing: float, percept: BallPercept) -> bool:
    """The percept within GATE of the true ball (bearing, relative distance)."""
    if abs(math.remainder(percept.bearing - bearing, math.tau)) > GATE[0]:
        return False
    return distance > 0 and abs(percept.distance / distance - 1.0) <= GATE[1]
