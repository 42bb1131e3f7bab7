"""Head angles that centre a ground point, from the ERS-7 head chain (tabulated once)."""

from __future__ import annotations

import math
from bisect import bisect_left
from functools import cache

import numpy as np

from spqr.field import FIELD, Pose2D, camera_transform
from spqr.representations.modeling import BallModel, RobotPose
from spqr.representations.motion import MotionRequest
from spqr.representations.percepts import LandmarkPercept
from spqr.skills.params import SkillParams

NECK_X = 67.5  # pan axis, mm forward of the body centre (FIELD.md neck tilt joint)


@cache
def look_table() -> tuple[tuple[float, ...], tuple[tuple[float, float], ...]]:
    """Ball-centre distances (mm, increasing) whose point the optical axis hits, and the
    (tilt, nod) pairs that do it: the head goes down for near balls, the nod up for far ones."""
    pairs = ([(t, 0.0) for t in np.linspace(-1.3, 0.0, 27)]
             + [(0.0, n) for n in np.linspace(0.02, 0.4, 20)])
    distances, angles = [], []
    for tilt, nod in pairs:
        t = camera_transform(tilt, 0.0, nod)
        height, axis = t[2, 3], t[:3, 0]
        if axis[2] >= -1e-3:
            continue
        distances.append(t[0, 3] + (height - FIELD.ball_radius) / -axis[2] * axis[0])
        angles.append((tilt, nod))
    order = np.argsort(distances)
    ordered = np.asarray(angles)[order].tolist()
    return tuple(np.asarray(distances)[order].tolist()), tuple(map(tuple, ordered))


def look_at(lx: float, ly: float) -> tuple[float, float, float]:
    """(tilt, pan, nod) that centre a ball at (lx, ly) in the robot frame."""
    distances, angles = look_table()
    k = min(bisect_left(distances, math.hypot(lx, ly)), len(distances) - 1)
    tilt, nod = angles[k]  # floats already (the table is made of lists)
    return tilt, max(-1.5, min(1.5, math.atan2(ly, lx - NECK_X))), nod


def with_head(request: MotionRequest, pose: Pose2D, ball: BallModel, time: float) -> MotionRequest:
    """Look at the ball when it is known; else sweep side to side, far, near, then at the
    feet (a ball under the chin, common in a crowd, is below the near view)."""
    if ball.known:
        request.head_tilt, request.head_pan, request.head_nod = look_at(*pose.to_local(ball.x, ball.y))
    else:
        request.head_pan = 1.4 * math.sin(2.0 * time)
        request.head_tilt, request.head_nod = SCAN_VIEWS[int(time / math.pi) % len(SCAN_VIEWS)]
    return request


SCAN_VIEWS = ((0.0, 0.15), (-0.5, 0.0), (-1.1, 0.0))  # (tilt, nod) rad: far, near, feet


# Beacons and goal centres: the set of their positions is the same in either team frame
# (the field is symmetric under the half-turn), so looking needs no side.
LANDMARKS = tuple((b.x, b.y) for b in FIELD.beacons) + tuple((g.line_x, 0.0)
                                                            for g in FIELD.goals.values())
HORIZON = (0.0, 0.1)  # (tilt, nod) rad: the view of beacons and goals beyond a metre


def glance(request: MotionRequest, pose: RobotPose, ball: BallModel, time: float,
           params: SkillParams, blind: float = 0.0) -> MotionRequest:
    """Active localization, as the seed's scan while the pose is invalid: the head turns to
    landmarks when the pose is invalid or no landmark has been seen for `glance_blind` s
    (`blind`: a tight cloud fitted to lines alone may be metres off, as a kidnapped robot
    facing the side line is: a sweep of the horizon, `lost_share` of the time, until one is
    seen) or uncertain (a `glance_time` look at one landmark every `glance_period`, a
    different one each time), unless a known ball is near enough to be in play."""
    if ball.known and math.hypot(ball.x - pose.x, ball.y - pose.y) < params.glance_ball_distance:
        return request
    period = params.glance_period
    phase, cycle = time % period, int(time // period)
    if not pose.valid or blind > params.glance_blind:
        if phase < params.lost_share * period:
            request.head_tilt, request.head_nod = HORIZON
            request.head_pan = 1.4 * math.sin(2.5 * time)
        return request
    if pose.deviation <= params.glance_deviation or phase >= params.glance_time:
        return request
    here = Pose2D(pose.x, pose.y, pose.theta)
    bearings = sorted(b for b in (landmark_pan(*here.to_local(x, y)) for x, y in LANDMARKS)
                      if abs(b) < 1.4)
    if bearings:
        request.head_tilt, request.head_nod = HORIZON
        request.head_pan = bearings[cycle % len(bearings)]
    return request


class LandmarkClock:
    """Seconds since a beacon, post or goal was last in view: the `blind` of `glance`."""

    def __init__(self) -> None:
        self.seen: float | None = None

    def update(self, landmarks: LandmarkPercept, time: float) -> float:
        if self.seen is None or landmarks.beacons or landmarks.posts or landmarks.goals:
            self.seen = time
        return time - self.seen


def landmark_pan(lx: float, ly: float) -> float:
    """The pan that turns the camera to a landmark at (lx, ly) in the robot frame."""
    return math.atan2(ly, lx - NECK_X)
