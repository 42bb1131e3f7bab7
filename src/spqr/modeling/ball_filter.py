"""The `ball_filter` module: the ball's Kalman filter (`ball_kalman`) in the robot stack.

Each frame the ball rolls on (friction), a seen ball is turned into the field frame by the
pose and fused unless gated out as a false ball, and the robot's own kick or a ball at its
feet resets the velocity's covariance. Parameters: `BallKalmanParams` (`[params.ball_filter]`).
"""

from __future__ import annotations

import math

import numpy as np

from spqr.core import Blackboard, Module, register
from spqr.field import Pose2D
from spqr.modeling.ball_kalman import BallKalman, BallKalmanParams, percept_covariance
from spqr.representations.modeling import BallModel, FrameInfo, RobotPose
from spqr.representations.motion import MotionInfo, Posture
from spqr.representations.percepts import BallPercept


@register("ball_filter")
class BallFilter(Module):
    """Ball position and velocity with their covariance; false balls gated out."""

    requires = (BallPercept, RobotPose, FrameInfo)
    uses = (MotionInfo,)  # a kick running: the velocity is about to change
    provides = (BallModel,)
    Params = BallKalmanParams

    def __init__(self, params: BallKalmanParams | None = None) -> None:
        super().__init__(params)
        self.filter = BallKalman(self.params)
        self.last_time: float | None = None

    def update(self, bb: Blackboard) -> None:
        percept, pose, frame = bb[BallPercept], bb[RobotPose], bb[FrameInfo]
        dt = 0.0 if self.last_time is None else frame.time - self.last_time
        self.last_time = frame.time
        kf = self.filter
        kf.predict(dt)
        x, y = kf.state.mean[:2].tolist()
        near = math.hypot(x - pose.x, y - pose.y) < self.params.contact_radius
        motion = bb.get(MotionInfo)
        if near or (motion is not None and motion.posture is Posture.KICKING):
            kf.kicked()
        if percept.seen:
            z = np.array(Pose2D(pose.x, pose.y, pose.theta).to_global(percept.x, percept.y))
            kf.observe(z, percept_covariance(pose.x, pose.y, pose.theta, percept.x, percept.y,
                                             pose.deviation, self.params))
        st = kf.state
        bb[BallModel] = BallModel(*st.mean.tolist(), st.age, st.deviation)
