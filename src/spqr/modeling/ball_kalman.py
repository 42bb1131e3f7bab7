"""A Kalman filter of the ball's position and velocity on the field (team frame, mm, mm/s).

The prediction rolls the ball with the carpet's constant deceleration (the simulator's
`BallParams.deceleration`; a real carpet is the same Coulomb friction), so a kicked ball
stops where it would and its velocity is not kept forever as a constant-velocity model
would. Percepts come with their own error ellipse: relative error along the line of sight,
bearing error across it, and the robot's pose deviation; a percept whose Mahalanobis
distance to the prediction is beyond the gate is a false ball (a red jersey, a ghost of the
colour table) and is not fused. Rejected percepts that agree with each other for `confirm`
frames mean the ball really moved (another robot kicked it, the referee placed it): the
track restarts there. A kick of this robot or the ball touching it makes the velocity
unknown again (its covariance is reset), which the next percepts then measure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from spqr.modeling.ball_kalman_kernel import fuse, roll


@dataclass(frozen=True, slots=True)
class BallKalmanParams:
    deceleration: float = 450.0     # mm/s^2: rolling friction on the carpet
    accel_sigma: float = 400.0      # mm/s^2: unmodelled accelerations (white noise)
    distance_ratio: float = 0.12    # percept distance error / distance (1 sigma)
    bearing_sigma: float = 0.04     # rad, percept bearing error (1 sigma)
    min_sigma: float = 25.0         # mm: floor of a percept's error along either axis
    velocity_sigma: float = 800.0   # mm/s: velocity spread of a new track or after a kick
    gate: float = 13.8              # Mahalanobis^2 beyond which a percept is rejected (chi^2 2 dof, 99.9 %)
    confirm: int = 4                # rejected percepts in a row that agree restart the track
    confirm_radius: float = 300.0   # mm: how close they must be to each other
    contact_radius: float = 220.0   # mm from the robot's centre: the ball may be touching it
    forget_after: float = 2.5       # s unseen: the next percept starts a new track, ungated
    max_speed: float = 3000.0       # mm/s: no ball rolls faster (a kick's top speed)


@dataclass(slots=True)
class BallState:
    """Mean (x, y, vx, vy) and its 4x4 covariance; `age` is s since the last fused percept."""

    mean: np.ndarray = field(default_factory=lambda: np.zeros(4))
    cov: np.ndarray = field(default_factory=lambda: np.diag([1e8, 1e8, 1e6, 1e6]))
    age: float = 1e6

    @property
    def deviation(self) -> float:
        """1-sigma position spread: the square root of the x-y covariance's larger eigenvalue."""
        a, b, c = self.cov[0, 0], self.cov[0, 1], self.cov[1, 1]
        return math.sqrt(max(0.5 * (a + c) + math.sqrt(0.25 * (a - c) ** 2 + b * b), 0.0))


def percept_covariance(robot_x: float, robot_y: float, robot_theta: float, local_x: float,
                       local_y: float, pose_deviation: float, p: BallKalmanParams) -> np.ndarray:
    """The 2x2 covariance of a percept at (local_x, local_y) in the robot frame, on the
    field: radial `distance_ratio` and tangential `bearing_sigma` errors turned into the
    field frame (rot diag(radial^2, tangential^2) rot^T, written out), plus the pose's
    isotropic deviation."""
    d = math.hypot(local_x, local_y)
    radial = max(p.distance_ratio * d, p.min_sigma) ** 2
    tangential = max(p.bearing_sigma * d, p.min_sigma) ** 2
    heading = robot_theta + math.atan2(local_y, local_x)
    c, s = math.cos(heading), math.sin(heading)
    pose = pose_deviation ** 2
    xy = c * s * (radial - tangential)
    return np.array([[c * c * radial + s * s * tangential + pose, xy],
                     [xy, s * s * radial + c * c * tangential + pose]])


class BallKalman:
    """The filter: `predict(dt)` every frame, `observe(z, R)` for each ball percept,
    `kicked()` when the robot's own kick or body may have changed the ball's velocity."""

    def __init__(self, params: BallKalmanParams | None = None) -> None:
        self.params = params or BallKalmanParams()
        self.state = BallState()
        self.rejected: list[np.ndarray] = []  # the rejected percepts in a row (field frame)
        self.rejections = 0                    # percepts rejected so far (false balls)

    def predict(self, dt: float) -> None:
        """Roll the ball for dt seconds under friction; grow the covariance."""
        if dt <= 0.0:
            return
        p, st = self.params, self.state
        roll(st.mean, st.cov, dt, p.deceleration, p.accel_sigma ** 2)
        st.age += dt

    def observe(self, z: np.ndarray, r: np.ndarray) -> bool:
        """Fuse a percept z (field frame) with covariance r; False if it was gated out."""
        p, st = self.params, self.state
        if st.age > p.forget_after:
            self.restart(z, r)
            return True
        if fuse(st.mean, st.cov, z, r, p.gate, p.max_speed) > p.gate:
            self.rejections += 1
            self.rejected.append(z)
            if self.agree():
                self.restart(np.mean(self.rejected, axis=0), r)
            return False
        st.age = 0.0
        self.rejected.clear()
        return True

    def agree(self) -> bool:
        """Whether the last `confirm` rejected percepts lie within `confirm_radius` of their mean."""
        if len(self.rejected) < self.params.confirm:
            return False
        self.rejected = self.rejected[-self.params.confirm:]
        centre = np.mean(self.rejected, axis=0)
        return all(math.dist(z, centre) <= self.params.confirm_radius for z in self.rejected)

    def restart(self, z: np.ndarray, r: np.ndarray) -> None:
        """A new track at z: velocity unknown."""
        v = self.params.velocity_sigma ** 2
        cov = np.diag([0.0, 0.0, v, v])
        cov[:2, :2] = r
        self.state = BallState(np.array([z[0], z[1], 0.0, 0.0]), cov, 0.0)
        self.rejected.clear()

    def kicked(self) -> None:
        """The velocity may have changed: reset its covariance, keep the position."""
        v = self.params.velocity_sigma ** 2
        cov = self.state.cov.copy()
        cov[2:, :] = 0.0
        cov[:, 2:] = 0.0
        cov[2, 2] = cov[3, 3] = v
        self.state.cov = cov
