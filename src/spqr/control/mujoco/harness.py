"""Validation harness: play the walk engine in MuJoCo and measure what the physics does.

Figures are the ones the simulator's motion model and the benchmark need: speeds reached,
stability (trunk roll/pitch and camera height spread), falls, paw slip, odometry error.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from spqr.control.gait import GaitParameters
from spqr.control.joint import FRAME, RateLimiter
from spqr.control.mujoco.model import CARPET, SERVO, Carpet, Servo
from spqr.control.mujoco.sim import Sim
from spqr.control.walk import WalkEngine, WalkRequest, stance

SETTLE = 0.5  # s standing before the walk starts


@dataclass(frozen=True, slots=True)
class WalkMetrics:
    """What one walk trial measured; speeds in the robot frame over the steady window."""

    forward: float  # mm/s
    side: float  # mm/s
    turn: float  # rad/s
    roll_std: float  # deg
    pitch_std: float  # deg
    camera_height_std: float  # mm
    camera_height: float  # mm, mean
    falls: int
    seconds: float  # simulated walking time before a fall or the end
    slip: float  # mm/s, mean horizontal paw speed while on the carpet
    odometry_ratio: float  # measured distance / odometry distance over the steady window
    heading_error: float  # rad/s, measured minus odometry turn rate

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass(slots=True)
class WalkTrace:
    """Per-frame record of a walk: trunk pose, attitude, camera height, odometry, paw slip."""

    pose: list[np.ndarray] = field(default_factory=list)
    roll: list[float] = field(default_factory=list)
    pitch: list[float] = field(default_factory=list)
    camera: list[float] = field(default_factory=list)
    odometry: list[np.ndarray] = field(default_factory=list)
    slip: list[float] = field(default_factory=list)
    falls: int = 0

    def speeds(self, window: float) -> np.ndarray:
        """(N, 3) robot-frame (forward, side, turn) speeds over consecutive windows (s)."""
        n = max(1, round(window / FRAME))
        poses = np.array(self.pose)
        return np.array([_robot_frame_speeds(poses[i:i + n + 1])
                         for i in range(0, len(poses) - n, n)])

    def odometry_speeds(self, window: float) -> np.ndarray:
        n = max(1, round(window / FRAME))
        odo = np.array(self.odometry)
        return np.array([_robot_frame_speeds(odo[i:i + n + 1])
                         for i in range(0, len(odo) - n, n)])


def _record(sim: Sim, engine: WalkEngine, trace: WalkTrace, last_paws: np.ndarray) -> np.ndarray:
    roll, pitch = sim.roll_pitch
    trace.pose.append(sim.pose)
    trace.roll.append(roll)
    trace.pitch.append(pitch)
    trace.camera.append(sim.camera_height)
    o = engine.odometry
    trace.odometry.append(np.array([o.x, o.y, o.theta]))
    paws = sim.paws
    grounded = paws[:, 2] < 1.5
    if np.any(grounded):
        speed = np.linalg.norm((paws - last_paws)[:, :2], axis=1) / FRAME
        trace.slip.append(float(np.mean(speed[grounded])))
    return paws


def _robot_frame_speeds(poses: np.ndarray) -> tuple[float, float, float]:
    """Mean (forward, side, turn) speed of a pose track, each step in its own heading."""
    d = np.diff(poses, axis=0)
    yaw = poses[:-1, 2] + np.remainder(d[:, 2] + math.pi, math.tau) / 2 - math.pi / 2
    dyaw = np.remainder(d[:, 2] + math.pi, math.tau) - math.pi
    fwd = d[:, 0] * np.cos(yaw) + d[:, 1] * np.sin(yaw)
    side = -d[:, 0] * np.sin(yaw) + d[:, 1] * np.cos(yaw)
    t = len(d) * FRAME
    return float(fwd.sum() / t), float(side.sum() / t), float(dyaw.sum() / t)


def walk_trace(gait: GaitParameters, request: WalkRequest, seconds: float = 8.0,
               servo: Servo = SERVO, carpet: Carpet = CARPET) -> WalkTrace:
    """Stand still for SETTLE s, then walk `request` for `seconds` (or until a fall)."""
    sim = Sim(servo, carpet, ball=False)
    pose = stance(gait)
    sim.reset(pose, gait.body_pitch)
    sim.hold(pose, SETTLE)
    engine, limiter = WalkEngine(gait), RateLimiter(pose)
    trace = WalkTrace()
    paws = sim.paws
    for _ in range(round(seconds / FRAME)):
        sim.frame(limiter(engine.step(request)))
        paws = _record(sim, engine, trace, paws)
        if sim.fallen:
            trace.falls = 1
            break
    return trace


def walk_trial(gait: GaitParameters, request: WalkRequest, seconds: float = 8.0,
               warmup: float = 2.0, servo: Servo = SERVO, carpet: Carpet = CARPET
               ) -> WalkMetrics:
    """Walk `request` for `seconds`; measure after `warmup` seconds of walking."""
    trace = walk_trace(gait, request, seconds, servo, carpet)
    start = min(round(warmup / FRAME), max(len(trace.pose) - 2, 0))
    return metrics(trace, start)


def metrics(trace: WalkTrace, start: int) -> WalkMetrics:
    """Figures of a trace from frame `start` on (after the speed ramp)."""
    poses = np.array(trace.pose)[start:]
    odo = np.array(trace.odometry)[start:]
    fwd, side, turn = _robot_frame_speeds(poses)
    ofwd, oside, oturn = _robot_frame_speeds(odo)
    moved = math.hypot(fwd, side)
    believed = math.hypot(ofwd, oside)
    return WalkMetrics(
        forward=fwd, side=side, turn=turn,
        roll_std=float(np.degrees(np.std(trace.roll[start:]))),
        pitch_std=float(np.degrees(np.std(trace.pitch[start:]))),
        camera_height_std=float(np.std(trace.camera[start:])),
        camera_height=float(np.mean(trace.camera[start:])),
        falls=trace.falls, seconds=len(trace.pose) * FRAME,
        slip=float(np.mean(trace.slip)) if trace.slip else 0.0,
        odometry_ratio=moved / believed if believed > 1e-6 else 1.0,
        heading_error=turn - oturn,
    )


def request_tour(gait: GaitParameters, rng: np.random.Generator, seconds: float = 60.0,
                 hold: float = 2.0) -> tuple[int, float]:
    """Walk random omnidirectional requests (a new one every `hold` s) over the gait's whole
    envelope; (falls, seconds walked before the first fall or the end)."""
    sim = Sim(ball=False)
    pose = stance(gait)
    sim.reset(pose, gait.body_pitch)
    sim.hold(pose, SETTLE)
    engine, limiter = WalkEngine(gait), RateLimiter(pose)
    walked = 0.0
    for _ in range(round(seconds / hold)):
        request = WalkRequest(rng.uniform(-gait.max_backward, gait.max_forward),
                              rng.uniform(-gait.max_side, gait.max_side),
                              rng.uniform(-gait.max_turn, gait.max_turn))
        for _ in range(round(hold / FRAME)):
            sim.frame(limiter(engine.step(request)))
            walked += FRAME
            if sim.fallen:
                return 1, walked
    return 0, walked
