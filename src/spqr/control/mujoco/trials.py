"""Kick and block trials in MuJoCo: the ball effect of each kick, the width of each block.

Kicks start from the field players' stance with the ball placed on a grid over the kick's
window; the ball's peak speed and its direction of travel are what the simulator needs.
Blocks and stances are measured by the lateral extent of the robot's geoms low enough to
stop a rolling ball (below the ball's height), against the 800 mm goal.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from spqr.control.actions import Action, BallWindow
from spqr.control.gait import GaitParameters
from spqr.control.joint import FRAME, RateLimiter
from spqr.control.mujoco.model import BALL_RADIUS
from spqr.control.mujoco.sim import Sim
from spqr.control.walk import WalkEngine, WalkRequest, stance

GOAL_WIDTH = 800.0  # mm, FIELD.md (2005 rules)
BLOCK_HEIGHT = 2 * BALL_RADIUS  # mm: geoms lower than the ball's top stop a rolling ball
MOVING = 100.0  # mm/s: a ball slower than this after the kick counts as not kicked


@dataclass(frozen=True, slots=True)
class KickShot:
    """One kick: ball peak speed (mm/s), direction (rad, robot frame) and whether it moved."""

    ball: tuple[float, float]
    contact_time: float  # s from the kick's start to the ball first moving
    speed: float
    direction: float
    distance: float  # mm rolled within 2 s of the kick's end
    hit: bool
    fell: bool
    max_tilt: float  # deg, largest trunk roll or pitch change from the stance (robot safety)


@dataclass(frozen=True, slots=True)
class KickEffect:
    """A kick's effect over its ball window: speed and direction spread, hit rate."""

    name: str
    speed_mean: float
    speed_std: float
    direction_mean: float  # deg
    direction_std: float  # deg
    distance_mean: float
    contact_time: float  # s, mean over hits
    hit_rate: float
    falls: int
    max_tilt: float  # deg, worst trunk tilt over all shots
    duration: float  # s
    shots: int

    def as_dict(self) -> dict[str, float | str]:
        return asdict(self)


def kick_shot(action: Action, ball: tuple[float, float], gait: GaitParameters) -> KickShot:
    sim = Sim(ball=True)
    pose = stance(gait)
    sim.reset(pose, gait.body_pitch, ball_at=ball)
    sim.hold(pose, 0.3)
    peak, direction, contact = 0.0, 0.0, math.nan
    upright = np.array(sim.roll_pitch)
    tilt = 0.0
    frames = action.motion.trajectory(pose)
    for i, frame in enumerate(frames):
        sim.frame(frame)
        tilt = max(tilt, float(np.max(np.abs(np.array(sim.roll_pitch) - upright))))
        _, _, vx, vy = sim.ball
        if math.isnan(contact) and math.hypot(vx, vy) > MOVING:
            contact = (i + 1) * FRAME
        if math.hypot(vx, vy) > peak:
            peak, direction = math.hypot(vx, vy), math.atan2(vy, vx)
    fell = False
    for _ in range(round(2.0 / FRAME)):
        sim.frame(frames[-1])
        fell = fell or sim.fallen
        tilt = max(tilt, float(np.max(np.abs(np.array(sim.roll_pitch) - upright))))
    distance = float(np.hypot(*(sim.ball[:2] - np.array(ball))))
    return KickShot(ball, contact, peak, direction, distance, peak > MOVING, fell,
                    math.degrees(tilt))


def kick_effect(action: Action, gait: GaitParameters, grid: int = 3) -> KickEffect:
    """Shoot the kick at a grid x grid of ball placements over its window."""
    assert action.window is not None, f"{action.name} has no ball window"
    xs = np.linspace(*action.window.x, grid)
    ys = np.linspace(*action.window.y, grid)
    shots = [kick_shot(action, (float(x), float(y)), gait) for x in xs for y in ys]
    hits = [s for s in shots if s.hit] or shots
    speeds = np.array([s.speed for s in hits])
    directions = np.degrees(np.unwrap([s.direction for s in hits]))
    return KickEffect(
        action.name, float(speeds.mean()), float(speeds.std()),
        float(directions.mean()), float(directions.std()),
        float(np.mean([s.distance for s in hits])),
        float(np.nanmean([s.contact_time for s in hits])) if any(s.hit for s in shots) else 0.0,
        sum(s.hit for s in shots) / len(shots), sum(s.fell for s in shots),
        max(s.max_tilt for s in shots), action.motion.duration, len(shots))


@dataclass(frozen=True, slots=True)
class WindowScan:
    """A kick shot at every ball placement of a grid (mm, robot frame): where it connects."""

    xs: np.ndarray
    ys: np.ndarray
    speed: np.ndarray  # (len(xs), len(ys)) ball peak speed, mm/s
    direction: np.ndarray  # deg
    fell: np.ndarray

    def window(self, speed_fraction: float = 0.6, spread: float = 30.0,
               containing: BallWindow | None = None
               ) -> tuple[tuple[float, float], tuple[float, float]] | None:
        """The largest rectangle of placements where every shot reaches `speed_fraction` of
        the kick's top speed (90th percentile: one freak shot does not set it) without a
        fall, its directions within `spread` deg of each other, and (if given) covering
        the window `containing`; ((x_min, x_max), (y_min, y_max)) or None if there is none."""
        top = float(np.percentile(self.speed, 90))
        good = (self.speed >= speed_fraction * top) & (self.speed > 0) & ~self.fell
        best, found = -1.0, None
        for i0, i1, j0, j1 in self._rectangles(containing):
            if not good[i0:i1 + 1, j0:j1 + 1].all():
                continue
            d = self.direction[i0:i1 + 1, j0:j1 + 1]
            area = (self.xs[i1] - self.xs[i0] + 1) * (self.ys[j1] - self.ys[j0] + 1)
            if d.max() - d.min() <= spread and area > best:
                best = area
                found = ((float(self.xs[i0]), float(self.xs[i1])),
                         (float(self.ys[j0]), float(self.ys[j1])))
        return found

    def _rectangles(self, containing: BallWindow | None):
        """Index ranges (i0, i1, j0, j1) of the grid's rectangles covering `containing`."""
        eps = 1e-6
        x0, x1 = containing.x if containing else (math.inf, -math.inf)
        y0, y1 = containing.y if containing else (math.inf, -math.inf)
        nx, ny = len(self.xs), len(self.ys)
        for i0 in np.nonzero(self.xs <= x0 + eps)[0] if containing else range(nx):
            for i1 in range(i0, nx):
                if self.xs[i1] < x1 - eps:
                    continue
                for j0 in np.nonzero(self.ys <= y0 + eps)[0] if containing else range(ny):
                    for j1 in range(j0, ny):
                        if self.ys[j1] >= y1 - eps:
                            yield int(i0), i1, int(j0), j1


def window_scan(action: Action, gait: GaitParameters, xs: np.ndarray, ys: np.ndarray
                ) -> WindowScan:
    """Shoot `action` at every (x, y) of the grid: the measured extent of its ball window."""
    shots = [[kick_shot(action, (float(x), float(y)), gait) for y in ys] for x in xs]
    return WindowScan(np.asarray(xs, float), np.asarray(ys, float),
                      np.array([[s.speed if s.hit else 0.0 for s in row] for row in shots]),
                      np.degrees(np.array([[s.direction for s in row] for row in shots])),
                      np.array([[s.fell for s in row] for row in shots]))


@dataclass(frozen=True, slots=True)
class Coverage:
    """Lateral extent (mm, robot frame) of the body below ball height, and goal coverage."""

    left: float
    right: float
    reach_time: float  # s until 90 % of the final width (blocks); 0 for stances
    fell: bool = False

    @property
    def width(self) -> float:
        return self.left - self.right

    @property
    def goal_fraction(self) -> float:
        """Share of the 800 mm goal mouth covered with the robot on the goal's centre line."""
        half = GOAL_WIDTH / 2
        return max(0.0, min(self.left, half) - max(self.right, -half)) / GOAL_WIDTH

    def as_dict(self) -> dict[str, float]:
        return {"left": self.left, "right": self.right, "width": self.width,
                "goal_fraction": self.goal_fraction, "reach_time": self.reach_time,
                "fell": float(self.fell)}


def block_coverage(action: Action, gait: GaitParameters) -> Coverage:
    """Play a block from the gait's stance; the extent at its end, measured from where the
    keeper stood (a block that shifts the body sideways covers that side), how fast it got
    there, and whether the robot fell."""
    sim = Sim(ball=False)
    pose = stance(gait)
    sim.reset(pose, gait.body_pitch)
    sim.hold(pose, 0.3)
    y0 = sim.pose[1]
    widths, extents = [], []
    fell = False
    for frame in action.motion.trajectory(pose):
        sim.frame(frame)
        lo, hi = sim.geom_extent_y(BLOCK_HEIGHT)
        extents.append((hi - y0, lo - y0))
        widths.append(hi - lo)
        fell = fell or sim.fallen
    left, right = extents[-1]
    reached = next(i for i, w in enumerate(widths) if w >= 0.9 * widths[-1])
    return Coverage(left, right, reached * FRAME, fell)


def stance_coverage(gait: GaitParameters, seconds: float = 3.0) -> Coverage:
    """Mean extent while walking in place: the goal a walking keeper covers with its body."""
    sim = Sim(ball=False)
    pose = stance(gait)
    sim.reset(pose, gait.body_pitch)
    sim.hold(pose, 0.3)
    engine, limiter = WalkEngine(gait), RateLimiter(pose)
    lefts, rights = [], []
    for _ in range(round(seconds / FRAME)):
        sim.frame(limiter(engine.step(WalkRequest())))
        lo, hi = sim.geom_extent_y(BLOCK_HEIGHT)
        y0 = sim.pose[1]
        lefts.append(hi - y0)
        rights.append(lo - y0)
    return Coverage(float(np.mean(lefts)), float(np.mean(rights)), 0.0)


@dataclass(frozen=True, slots=True)
class GazeError:
    """Angle (deg) between the camera axis and a tracked point while walking."""

    mean: float
    p95: float
    max: float


def gaze_while_walking(gait: GaitParameters, request: WalkRequest,
                       point: tuple[float, float, float] = (1500.0, 300.0, BALL_RADIUS),
                       seconds: float = 6.0, warmup: float = 2.0) -> GazeError:
    """Track a fixed carpet point with the head while walking; the head knows the robot's
    true pose on the carpet but not the body's sway, so the error is what walking costs
    the camera."""
    from spqr.control.motion import MotionEngine

    sim = Sim(ball=False)
    motion = MotionEngine(gait_name=gait.name, gaits={gait.name: gait})
    pose = stance(gait)
    sim.reset(pose, gait.body_pitch)
    sim.hold(pose, 0.3)
    target = np.array(point)
    errors = []
    for i in range(round(seconds / FRAME)):
        x, y, yaw = sim.pose
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = target[0] - x, target[1] - y
        motion.head.look_at((c * dx + s * dy, -s * dx + c * dy, target[2]))
        sim.frame(motion.step(request))
        if i * FRAME >= warmup:
            cam = sim.data.site_xpos[sim.camera_site] / 1e-3
            axis = sim.data.site_xmat[sim.camera_site].reshape(3, 3)[:, 0]
            ray = target - cam
            cos = float(axis @ ray / np.linalg.norm(ray))
            errors.append(math.degrees(math.acos(min(1.0, max(-1.0, cos)))))
    e = np.array(errors)
    return GazeError(float(e.mean()), float(np.percentile(e, 95)), float(e.max()))
