"""The `ball_tracker` module: an alpha-beta filter from ball percepts to the `BallModel`."""

from __future__ import annotations

import math
from dataclasses import dataclass

from spqr.core import Blackboard, Module, register
from spqr.representations.modeling import BallModel, FrameInfo, RobotPose
from spqr.representations.percepts import BallPercept


@dataclass(frozen=True, slots=True)
class BallTrackerParams:
    alpha: float = 0.5  # share of a position residual taken each frame
    beta: float = 0.08  # share of a residual over the time gap taken into the velocity


@register("ball_tracker")
class BallTracker(Module):
    """An alpha-beta filter on the ball: percepts are noisy (~8 % of the distance), so the
    velocity must come from many frames, not from one difference."""

    requires = (BallPercept, RobotPose, FrameInfo)
    provides = (BallModel,)
    Params = BallTrackerParams

    def __init__(self, params: BallTrackerParams | None = None) -> None:
        super().__init__(params)
        self.alpha, self.beta = self.params.alpha, self.params.beta
        self.model = BallModel()
        self.last_time = 0.0

    def update(self, bb: Blackboard) -> None:
        percept, pose, frame = bb[BallPercept], bb[RobotPose], bb[FrameInfo]
        dt = frame.time - self.last_time
        self.last_time = frame.time
        old = self.model
        if not percept.seen:
            self.model = BallModel(old.x, old.y, old.vx, old.vy, old.age + dt)
        else:
            # `Pose2D.to_global`'s float operations, without building a frozen pose each frame
            c, sn = math.cos(pose.theta), math.sin(pose.theta)
            zx = pose.x + c * percept.x - sn * percept.y
            zy = pose.y + sn * percept.x + c * percept.y
            gap = old.age + dt  # time since the previous estimate was last corrected
            if old.age > 0.5 or gap <= 0.0:  # lost for a while: start again from this percept
                self.model = BallModel(zx, zy, 0.0, 0.0, 0.0)
            else:
                px, py = old.x + old.vx * gap, old.y + old.vy * gap
                rx, ry = zx - px, zy - py
                self.model = BallModel(px + self.alpha * rx, py + self.alpha * ry,
                                       old.vx + self.beta / gap * rx, old.vy + self.beta / gap * ry,
                                       0.0)
        bb[BallModel] = self.model
