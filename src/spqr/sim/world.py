"""The true world: robots as capsule bodies, the ball, goals; stepped by the numba kernel.

The world knows nothing of the robot stack: it takes `MotionRequest`s and returns true
poses, the odometry a walk engine counts, and events. A request waits in the motion buffer
(`MotionFidelity.latency_frames`), then the walk engine executes it within the envelope of
`spqr.field.walk`; the body walks that executed request times the measured scale, with a
slowly varying error. Deterministic from its `numpy.random.Generator`.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from spqr.field import FIELD, ROBOT, Field, Pose2D, normalize_angle
from spqr.field.walk import ODOMETRY_WINDOW
from spqr.representations.game import TeamColor
from spqr.representations.motion import (
    MotionInfo,
    MotionRequest,
    MotionType,
    OdometryData,
    Posture,
)
from spqr.sim import state as S
from spqr.sim.errors import SimError
from spqr.sim.params import SimParams
from spqr.sim.physics import fall, step_world
from spqr.sim.sway import BodySway

TICK = 0.008  # s, one motion frame (FIELD.md: 8 ms joint commands)

POSTURES = {
    S.POSTURE_STANDING: Posture.STANDING, S.POSTURE_WALKING: Posture.WALKING,
    S.POSTURE_KICKING: Posture.KICKING, S.POSTURE_BLOCKING: Posture.BLOCKING,
    S.POSTURE_FALLEN: Posture.FALLEN, S.POSTURE_PENALIZED: Posture.PENALIZED,
}
BUSY = (Posture.KICKING, Posture.BLOCKING, Posture.FALLEN)  # a static motion still running


@dataclass(slots=True)
class StepEvents:
    """What happened during one `World.step`."""

    goal: int = 0  # +1 ball entered the goal at +x, -1 at -x, 0 none
    ticks: int = 0  # ticks actually simulated (a goal stops the step early)


@dataclass(slots=True)
class RobotSlot:
    """A robot's identity and the state the kernel does not need."""

    team: TeamColor
    number: int  # 1..4, 1 is the goalkeeper
    head: np.ndarray  # tilt, pan, nod (rad): its row of `World.heads`
    odometry: OdometryData = field(default_factory=OdometryData)  # "truth" odometry only
    last_pose: Pose2D = field(default_factory=Pose2D)
    gait: str = "normal"
    buffer: deque[MotionRequest] = field(default_factory=deque)  # requests not executed yet


class World:
    """Robots, ball and goals on the 2005 field, advanced in 8 ms ticks."""

    def __init__(self, teams: list[tuple[TeamColor, int]], rng: np.random.Generator,
                 params: SimParams | None = None, field_model: Field = FIELD) -> None:
        self.field = field_model
        self.params = params or SimParams()
        self.rng = rng
        n = len(teams)
        self.heads = np.zeros((n, 3))  # tilt, pan, nod (rad); each slot's head is its row
        self.slots = [RobotSlot(team, number, self.heads[i])
                      for i, (team, number) in enumerate(teams)]
        self.robots = np.zeros((n, S.ROBOT_COLUMNS))
        self.ball = np.zeros(S.BALL_COLUMNS)
        self.push = np.zeros((n, n), dtype=np.int64)
        self.touch_count = np.zeros(n, dtype=np.int64)
        self.kick_count = np.zeros(n, dtype=np.int64)
        self.distance_walked = np.zeros(n)
        self.events = np.array([0, -1], dtype=np.int64)
        self.tick = 0
        self.kernel_params = self._kernel_params()
        motion = self.params.motion
        self._error_std = body_error_std(motion.noise_correlation)
        self.scale_error = 1.0 + motion.scale_spread * rng.standard_normal((n, 4))  # F, B, S, W
        self.sway = BodySway(n, rng)
        for i, slot in enumerate(self.slots):
            self.robots[i, S.TEAM] = slot.team.code
            self._set_gait(i, "normal")
            slot.buffer.extend(MotionRequest() for _ in range(motion.latency_frames))
        head = [ROBOT.joint_limits[j] for j in ("head_tilt", "head_pan", "head_nod")]
        self._head_speed = np.array([j.max_speed for j in head])
        self._head_low = np.array([j.low for j in head])
        self._head_high = np.array([j.high for j in head])

    def _kernel_params(self) -> np.ndarray:
        f, b, ball = self.field, self.params.body, self.params.ball
        p = np.zeros(S.PARAM_COUNT)
        p[S.P_DT] = TICK
        p[S.P_HALF_LENGTH], p[S.P_RADIUS], p[S.P_BLOCK_HALF] = b.half_length, b.radius, b.block_half_width
        p[S.P_BALL_R], p[S.P_BALL_DECEL] = f.ball_radius, ball.deceleration
        p[S.P_BALL_REST_ROBOT], p[S.P_BALL_REST_GOAL] = ball.robot_restitution, ball.goal_restitution
        p[S.P_BALL_MAX] = ball.max_speed
        p[S.P_CARPET_X], p[S.P_CARPET_Y] = f.carpet_length / 2, f.carpet_width / 2
        p[S.P_GOAL_X], p[S.P_GOAL_HALF], p[S.P_GOAL_DEPTH] = f.half_length, f.goal_width / 2, f.goal_depth
        p[S.P_POST_R] = 25.0
        p[S.P_TOPPLE], p[S.P_GETUP] = b.side_push_topple, b.getup_duration
        return p

    # --- reading -------------------------------------------------------------------------

    def __len__(self) -> int:
        return len(self.slots)

    def pose(self, i: int) -> Pose2D:
        r = self.robots[i]
        return Pose2D(float(r[S.X]), float(r[S.Y]), float(r[S.TH]))

    def posture(self, i: int) -> Posture:
        return POSTURES[int(self.robots[i, S.POSTURE])]

    def postures(self) -> list[Posture]:
        """Every robot's posture, in index order (one array read)."""
        return [POSTURES[code] for code in self.robots[:, S.POSTURE].astype(np.int64).tolist()]

    def motion_info(self, i: int) -> MotionInfo:
        posture = self.posture(i)
        return MotionInfo(posture, posture in BUSY)

    def motion_infos(self) -> list[MotionInfo]:
        """`motion_info` of every robot, in index order."""
        return [MotionInfo(posture, posture in BUSY) for posture in self.postures()]

    @property
    def ball_position(self) -> tuple[float, float]:
        return float(self.ball[S.BX]), float(self.ball[S.BY])

    @property
    def ball_velocity(self) -> tuple[float, float]:
        return float(self.ball[S.BVX]), float(self.ball[S.BVY])

    @property
    def last_touch(self) -> int:
        """Index of the last robot that touched the ball, -1 if none since the last placement."""
        return int(self.events[S.E_LAST_TOUCH])

    def head_angles(self, i: int) -> tuple[float, float, float]:
        tilt, pan, nod = self.slots[i].head
        return float(tilt), float(pan), float(nod)

    def index(self, team: TeamColor, number: int) -> int:
        for i, slot in enumerate(self.slots):
            if slot.team == team and slot.number == number:
                return i
        raise SimError(f"no robot {team.value} {number} in this world")

    # --- placing (referee and scenarios) -------------------------------------------------

    def place_robot(self, i: int, x: float, y: float, theta: float) -> None:
        """Teleport robot i (kick-off placement, penalty return): odometry does not see it."""
        r = self.robots[i]
        r[S.X], r[S.Y], r[S.TH] = x, y, normalize_angle(theta)
        r[S.VX] = r[S.VY] = r[S.VW] = 0.0
        self.slots[i].last_pose = self.pose(i)

    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        self.ball[:] = (x, y, vx, vy)
        self.events[S.E_LAST_TOUCH] = -1

    def set_penalized(self, i: int, penalized: bool) -> None:
        r = self.robots[i]
        r[S.POSTURE] = S.POSTURE_PENALIZED if penalized else S.POSTURE_STANDING
        r[S.VX] = r[S.VY] = r[S.VW] = r[S.CVX] = r[S.CVY] = r[S.CVW] = 0.0
        r[S.EVX] = r[S.EVY] = r[S.EVW] = 0.0
        r[S.TIMER] = r[S.SIDE_PUSH] = 0.0

    def fall(self, i: int) -> None:
        """Robot i falls over and gets up after the body model's get-up time (as the physics
        topples a robot pushed from the side)."""
        fall(self.robots, i, self.params.body.getup_duration)

    def falls(self, i: int) -> int:
        """How often robot i has fallen so far."""
        return int(self.robots[i, S.FALLS])

    # --- acting ------------------------------------------------------------------------

    def command(self, i: int, request: MotionRequest, dt: float) -> None:
        """Queue a motion request and execute the one whose buffer time is up: walk targets,
        a kick/block start, head motion over `dt` s."""
        request = self._due(i, request)
        self._move_heads(self.heads[i:i + 1], [request], dt)
        self._execute(i, request)

    def command_all(self, requests: list[MotionRequest], dt: float) -> None:
        """`command` for every robot, in index order (kicks draw from the rng in that
        order), with the heads of all moved at once."""
        due = [self._due(i, request) for i, request in enumerate(requests)]
        self._move_heads(self.heads, due, dt)
        for i, request in enumerate(due):
            self._execute(i, request)

    def _due(self, i: int, request: MotionRequest) -> MotionRequest:
        """The request robot i executes now: the oldest in its motion buffer, if it has one."""
        buffer = self.slots[i].buffer
        if not buffer:
            return request
        buffer.append(request)
        return buffer.popleft()

    def _execute(self, i: int, request: MotionRequest) -> None:
        """Walk targets or the start of a kick or block, unless a static action, a fall or a
        penalty is running (it runs to its end)."""
        r = self.robots[i]
        posture = int(r[S.POSTURE])
        if posture not in (S.POSTURE_STANDING, S.POSTURE_WALKING):
            return
        if request.gait != self.slots[i].gait:
            self._set_gait(i, request.gait)
        if request.motion is MotionType.WALK:
            r[S.CVX], r[S.CVY], r[S.CVW] = request.vx, request.vy, request.omega
        elif request.motion is MotionType.KICK:
            self._start_kick(i, request.kick.value)
        elif request.motion is MotionType.BLOCK:
            self._start_static(i, S.POSTURE_BLOCKING, self.params.body.block_duration)
        else:
            r[S.CVX] = r[S.CVY] = r[S.CVW] = 0.0

    def _move_heads(self, heads: np.ndarray, requests: list[MotionRequest], dt: float) -> None:
        """Head joints (rows of `heads`, in place) move towards the requests' angles."""
        targets = np.array([(r.head_tilt, r.head_pan, r.head_nod) for r in requests], float)
        move_heads(heads, targets, self._head_low, self._head_high, self._head_speed, dt)

    def _set_gait(self, i: int, gait: str) -> None:
        try:
            limits = self.params.gaits[gait]
        except KeyError:
            raise SimError(f"unknown gait {gait!r} (known: {', '.join(self.params.gaits)})") from None
        r = self.robots[i]
        r[S.MAX_FWD:S.EACC_W + 1] = (limits.max_forward, limits.max_backward, limits.max_side,
                                     limits.max_turn, limits.engine_accel_forward,
                                     limits.engine_accel_side, limits.engine_accel_turn)
        scales = np.array((limits.scale_forward, limits.scale_backward, limits.scale_side,
                           limits.scale_turn))
        r[S.OSCALE_F:S.OSCALE_W + 1] = scales
        r[S.SCALE_F:S.SCALE_W + 1] = self.scale_error[i] * scales
        r[S.LAG_F:S.LAG_W + 1] = [lag_share(lag) for lag in (
            limits.lag_forward, limits.lag_backward, limits.lag_side, limits.lag_turn)]
        r[S.NOISE_F:S.NOISE_W + 1] = self._error_std * np.array(
            (limits.noise_forward, limits.noise_backward, limits.noise_side, limits.noise_turn))
        self.slots[i].gait = gait

    def _start_static(self, i: int, posture: int, duration: float) -> None:
        r = self.robots[i]
        r[S.POSTURE], r[S.TIMER], r[S.ELAPSED] = posture, duration, 0.0
        r[S.CVX] = r[S.CVY] = r[S.CVW] = 0.0

    def _start_kick(self, i: int, kick: str) -> None:
        model = self.params.kicks[kick]
        self._start_static(i, S.POSTURE_KICKING, model.duration)
        r = self.robots[i]
        r[S.K_CONTACT], r[S.K_DONE] = model.contact_time, 0.0
        r[S.K_XMIN], r[S.K_XMAX] = model.x_min, model.x_max
        r[S.K_YMIN], r[S.K_YMAX] = model.y_min, model.y_max
        r[S.K_SPEED] = max(0.0, self.rng.normal(model.speed, model.speed_std))
        r[S.K_DIR] = self.rng.normal(model.direction, model.direction_std)

    def step(self, n_ticks: int) -> StepEvents:
        """Advance n ticks of 8 ms (stops early at a goal so the referee sees the ball in it)."""
        self._drift_body_error(n_ticks * TICK)
        self.events[S.E_GOAL] = 0
        goal_tick = step_world(self.robots, self.ball, self.kernel_params, n_ticks, self.push,
                               self.touch_count, self.kick_count, self.events,
                               self.distance_walked)
        ticks = goal_tick or n_ticks
        self.sway.step(self, ticks * TICK)
        self.tick += ticks
        return StepEvents(goal=int(self.events[S.E_GOAL]), ticks=ticks)

    def _drift_body_error(self, dt: float) -> None:
        """One step of the standardised body speed error (an Ornstein-Uhlenbeck process of
        unit variance and correlation time `noise_correlation`)."""
        a = math.exp(-dt / self.params.motion.noise_correlation)
        shocks = self.rng.normal(0.0, 1.0, (len(self.robots), S.ERR_W + 1 - S.ERR_X))
        drift_errors(self.robots, S.ERR_X, a, math.sqrt(1.0 - a * a), shocks)

    def odometry(self, i: int) -> OdometryData:
        """Robot i's accumulated odometry: what its walk engine executed, through the walk's
        calibrated scales ("walk"), or the true displacement ("truth")."""
        if self.params.motion.odometry == "walk":
            r = self.robots[i]
            return OdometryData(float(r[S.OX]), float(r[S.OY]), float(r[S.OTH]))
        slot, r = self.slots[i], self.robots[i]
        last = slot.last_pose
        dx, dy = last.to_local(float(r[S.X]), float(r[S.Y]))
        dth = normalize_angle(float(r[S.TH]) - last.theta)
        odo = slot.odometry
        ox, oy = Pose2D(odo.x, odo.y, odo.theta).to_global(dx, dy)
        slot.odometry = OdometryData(ox, oy, normalize_angle(odo.theta + dth))
        slot.last_pose = Pose2D(float(r[S.X]), float(r[S.Y]), float(r[S.TH]))
        return slot.odometry

    def odometry_all(self) -> list[OdometryData]:
        """Every robot's odometry this frame (the walk's counts of all in one array read)."""
        if self.params.motion.odometry == "walk":
            return [OdometryData(x, y, theta)
                    for x, y, theta in self.robots[:, [S.OX, S.OY, S.OTH]].tolist()]
        return [self.odometry(i) for i in range(len(self.slots))]

    def walk_speed(self, i: int) -> float:
        r = self.robots[i]
        return math.hypot(r[S.VX], r[S.VY])


@njit(cache=True)
def move_heads(heads: np.ndarray, targets: np.ndarray, low: np.ndarray, high: np.ndarray,
               speed: np.ndarray, dt: float) -> None:
    """Each head joint towards its target clipped to [low, high], at most speed * dt (rad)
    over the frame; one compiled loop for all robots (np.clip costs ~8 µs a call)."""
    for i in range(heads.shape[0]):
        for k in range(3):
            target = min(high[k], max(low[k], targets[i, k]))
            step = speed[k] * dt
            heads[i, k] += min(step, max(-step, target - heads[i, k]))


@njit(cache=True)
def drift_errors(robots: np.ndarray, first: int, a: float, c: float, shocks: np.ndarray
                 ) -> None:
    """robots[:, first + k] <- a * itself + c * shocks[:, k]: one step of the body speed
    errors of all robots in one compiled loop (numpy on the strided columns cost ~20 µs)."""
    for i in range(shocks.shape[0]):
        for k in range(shocks.shape[1]):
            robots[i, first + k] = robots[i, first + k] * a + c * shocks[i, k]


def lag_share(lag: float, dt: float = TICK) -> float:
    """Share of the gap to its target that a first-order lag of `lag` s closes in dt."""
    return 1.0 if lag <= 0.0 else -math.expm1(-dt / lag)


def body_error_std(correlation: float, window: float = ODOMETRY_WINDOW) -> float:
    """Stationary std of a unit-correlation-time-`correlation` Ornstein-Uhlenbeck process
    whose mean over `window` s has std 1: the scale that makes the calibration's 1 s
    relative std come out over 1 s (Gardiner: var of the window mean is
    2 (tau/T)^2 (T/tau - 1 + exp(-T/tau)) times the stationary variance)."""
    r = correlation / window
    return 1.0 / math.sqrt(2.0 * r * r * (1.0 / r - 1.0 + math.exp(-1.0 / r)))
