"""Head angles that centre a ball without the lens inside it, from the ERS-7 head chain
(tabulated once); the scan, and the glances at landmarks."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
from numba import njit

from spqr.field import FIELD, ROBOT, Pose2D, camera_transform
from spqr.representations.modeling import BallModel, RobotPose
from spqr.representations.motion import MotionRequest
from spqr.representations.percepts import LandmarkPercept
from spqr.skills.params import SkillParams

NECK_X = 67.5  # pan axis, mm forward of the body centre (FIELD.md neck tilt joint)
LENS_CLEARANCE = 30.0  # mm kept between the lens and a near ball's surface
NEAR_BALL = 450.0  # mm: nearer balls are looked at by a search of the table, farther ones
# by the distance the optical axis reaches (their lens clearance is ample)
FAR_NOD = 0.4  # rad: the highest nod a ball on the ground needs
GAZE_STEP = 0.03  # rad between the tabulated elevations
PAN_STEP = 0.05  # rad between the tabulated pans
PAN_WINDOW = 0.35  # rad either side of the neck's bearing of a near ball searched for its pan
TAN_H, TAN_V = math.tan(ROBOT.fov_horizontal / 2), math.tan(ROBOT.fov_vertical / 2)


@dataclass(frozen=True, slots=True)
class GazeTable:
    """Head poses on one path of elevations, and for near balls each at every tabulated pan
    with where it puts the camera (robot frame, standing stance)."""

    path: np.ndarray  # (E, 2) tilt, nod: the elevations, increasing
    reach: np.ndarray  # (R,) mm ahead where path row r's optical axis at pan 0 meets ball
    # height (the first R rows look down)
    pans: np.ndarray  # (P,) the tabulated pans, increasing
    view: np.ndarray  # (P, N, 3, 3) camera axes transposed (rows x, y, z), the N lowest rows
    lens: np.ndarray  # (P, N, 3) the lens, mm


@cache
def gaze_table() -> GazeTable:
    """The elevation path: the nod all the way down while the neck tilts from its lowest to
    level (a nose-down nod keeps the lens farthest from a near ball), then the nod rises
    for far balls (tabulated once, from the shared head chain)."""
    tilt, nod = ROBOT.joint_limits["head_tilt"], ROBOT.joint_limits["head_nod"]
    path = np.array([(t, nod.low) for t in np.arange(tilt.low, tilt.high, GAZE_STEP)]
                    + [(tilt.high, n) for n in np.arange(nod.low, FAR_NOD + 1e-9, GAZE_STEP)])
    level = np.array([camera_transform(t, 0.0, n, ROBOT) for t, n in path])
    lens, axis = level[:, :3, 3], level[:, :3, 0]
    down = axis[:, 2] < -1e-3
    reach = lens[down, 0] + (lens[down, 2] - FIELD.ball_radius) / -axis[down, 2] * axis[down, 0]
    rows = path[:int(np.searchsorted(reach, NEAR_BALL)) + 2]
    pan = ROBOT.joint_limits["head_pan"]
    pans = np.arange(pan.low, pan.high + 1e-9, PAN_STEP)
    chains = np.array([[camera_transform(t, p, n, ROBOT) for t, n in rows] for p in pans])
    view = np.ascontiguousarray(np.swapaxes(chains[..., :3, :3], -1, -2))
    return GazeTable(path, reach, pans, view, np.ascontiguousarray(chains[..., :3, 3]))


def look_at(lx: float, ly: float) -> tuple[float, float, float]:
    """(tilt, pan, nod) that bring a ball at (lx, ly) (robot frame, mm) nearest the image
    centre with the lens at least LENS_CLEARANCE off it: a ball nearer than ~150 mm ahead is
    then below the image's edge rather than around the lens (no pixel of it either way)."""
    table = gaze_table()
    pan = math.atan2(ly, lx - NECK_X)
    distance = math.hypot(lx, ly)
    if distance < NEAR_BALL:
        return _near_gaze(table, lx, ly, pan)
    tilt, nod = table.path[min(int(np.searchsorted(table.reach, distance)), len(table.reach) - 1)]
    return float(tilt), max(table.pans[0], min(table.pans[-1], pan)), float(nod)


def _near_gaze(table: GazeTable, lx: float, ly: float, pan: float) -> tuple[float, float, float]:
    """The tabulated pose, pan within PAN_WINDOW of `pan`, nearest the image centre among
    those with the lens clear of the ball (the clearest one when none is)."""
    lo, hi = np.searchsorted(table.pans, (pan - PAN_WINDOW, pan + PAN_WINDOW))
    lo = min(int(lo), len(table.pans) - 1)
    p, e = _clearest_centring(table.view, table.lens, lo, max(int(hi), lo + 1), float(lx), float(ly),
                              FIELD.ball_radius, FIELD.ball_radius + LENS_CLEARANCE)
    tilt, nod = table.path[e]
    return float(tilt), float(table.pans[p]), float(nod)


@njit(cache=True)
def _clearest_centring(view: np.ndarray, lens: np.ndarray, lo: int, hi: int, bx: float,
                       by: float, bz: float, clear: float) -> tuple[int, int]:
    """(pan column, row) in columns lo..hi-1 whose camera has the ball point nearest the
    image centre (in half-FOV fractions) with the lens at least `clear` from it; the
    farthest lens when none is that far."""
    best, best_p, best_e = math.inf, lo, 0
    far, far_p, far_e = -1.0, lo, 0
    for p in range(lo, hi):
        for e in range(view.shape[1]):
            dx, dy, dz = bx - lens[p, e, 0], by - lens[p, e, 1], bz - lens[p, e, 2]
            gap = math.sqrt(dx * dx + dy * dy + dz * dz)
            if gap > far:
                far, far_p, far_e = gap, p, e
            v = view[p, e]
            depth = v[0, 0] * dx + v[0, 1] * dy + v[0, 2] * dz
            if gap < clear or depth <= 1.0:
                continue
            side = abs(v[1, 0] * dx + v[1, 1] * dy + v[1, 2] * dz) / (depth * TAN_H)
            up = abs(v[2, 0] * dx + v[2, 1] * dy + v[2, 2] * dz) / (depth * TAN_V)
            if side * side + up * up < best:
                best, best_p, best_e = side * side + up * up, p, e
    return (best_p, best_e) if best < math.inf else (far_p, far_e)


def with_head(request: MotionRequest, pose: Pose2D, ball: BallModel, time: float) -> MotionRequest:
    """Look at the ball when it is known; else `scan`."""
    if ball.known:
        request.head_tilt, request.head_pan, request.head_nod = look_at(*pose.to_local(ball.x, ball.y))
    else:
        request.head_tilt, request.head_pan, request.head_nod = scan(time)
    return request


# (tilt, nod) rad: far (0.4 m on), near (0.2-0.5 m), feet (0.15-0.3 m ahead, the nod down:
# a ball under the chin, common in a crowd and after losing it at the feet; the former
# feet view, tilt -1.1 and nod 0, saw no ball ahead at all, its lens inside one at 150-200 mm)
FAR, NEAR, FEET = (0.0, 0.15), (-0.5, 0.0), (-0.55, -0.26)
SCAN_VIEWS = (FAR, NEAR, FEET)


def scan(time: float, views: tuple[tuple[float, float], ...] = SCAN_VIEWS
         ) -> tuple[float, float, float]:
    """(tilt, pan, nod) of the search for a lost ball: side to side, one sweep (pi s) at
    each of `views` in turn."""
    tilt, nod = views[int(time / math.pi) % len(views)]
    return tilt, 1.4 * math.sin(2.0 * time), nod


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
