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

from spqr.experiments.schedule import FRAMES_PER_SECOND
from spqr.field import FIELD, Pose2D
from spqr.field.camera import CameraIntrinsics, camera_pose, global_to_pixel
from spqr.perception.object_metrics import GATE
from spqr.representations.percepts import BallPercept

SAMPLE_EVERY = 5
"""Frames between two samples (6 Hz): the projection costs ~20 us a robot."""
INTRINSICS = CameraIntrinsics.of()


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
        pose = Pose2D(*body)
        centre = np.array([ball[0], ball[1], FIELD.ball_radius])
        visible = in_view(centre, camera_pose(pose, head))
        self.sampled[i] += 1
        self.in_view[i] += visible
        if not percept.seen:
            return
        lx, ly = pose.to_local(*ball)
        if visible and within_gate(math.hypot(lx, ly), math.atan2(ly, lx), percept):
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


def in_view(centre: np.ndarray, camera: np.ndarray) -> bool:
    """The ball at global `centre` (mm) is in front of the camera at 4x4 pose `camera` and
    its image disc (radius f R / depth px) overlaps the frame."""
    depth = float((centre - camera[:3, 3]) @ camera[:3, 0])
    if depth <= FIELD.ball_radius:
        return False
    u, v, _ = global_to_pixel(centre, camera, INTRINSICS)
    radius = INTRINSICS.fu * FIELD.ball_radius / depth
    du = max(0.0, -float(u), float(u) - INTRINSICS.width)
    dv = max(0.0, -float(v), float(v) - INTRINSICS.height)
    return du * du + dv * dv < radius * radius


def within_gate(distance: float, bearing: float, percept: BallPercept) -> bool:
    """The percept within GATE of the true ball (bearing, relative distance)."""
    if abs(math.remainder(percept.bearing - bearing, math.tau)) > GATE[0]:
        return False
    return distance > 0 and abs(percept.distance / distance - 1.0) <= GATE[1]
