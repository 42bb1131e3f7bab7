"""The baseline team's modules: true pose, a simple ball tracker, the baseline behaviour."""

from __future__ import annotations

from spqr.core import Blackboard, Module, register
from spqr.field import Pose2D
from spqr.representations.game import GameState
from spqr.representations.modeling import (
    BallModel,
    FrameInfo,
    GroundTruthPose,
    PlayerIdentity,
    RobotPose,
)
from spqr.representations.motion import MotionRequest, MotionType
from spqr.representations.percepts import BallPercept
from spqr.robot.baseline.behavior import BaselineParams, decide


@register("true_pose")
class TruePoseProvider(Module):
    """Localization by looking at the simulator's truth: the baseline's honest shortcut."""

    requires = (GroundTruthPose,)
    provides = (RobotPose,)

    def update(self, bb: Blackboard) -> None:
        truth = bb[GroundTruthPose]
        bb[RobotPose] = RobotPose(truth.x, truth.y, truth.theta, 0.0, True)


@register("ball_tracker")
class BallTracker(Module):
    """An alpha-beta filter on the ball: percepts are noisy (~8 % of the distance), so the
    velocity must come from many frames, not from one difference."""

    requires = (BallPercept, RobotPose, FrameInfo)
    provides = (BallModel,)

    def __init__(self, alpha: float = 0.5, beta: float = 0.08, **params: object) -> None:
        super().__init__(alpha=alpha, beta=beta, **params)
        self.alpha, self.beta = alpha, beta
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
            zx, zy = Pose2D(pose.x, pose.y, pose.theta).to_global(percept.x, percept.y)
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


@register("baseline_behavior")
class BaselineBehavior(Module):
    """Go to the ball and kick it towards the opponent goal; the keeper guards its goal."""

    requires = (GameState, PlayerIdentity, RobotPose, BallModel, FrameInfo)
    provides = (MotionRequest,)

    def __init__(self, **params: float) -> None:
        super().__init__(**params)
        self.tuning = BaselineParams(**params)

    def update(self, bb: Blackboard) -> None:
        game, me, pose = bb[GameState], bb[PlayerIdentity], bb[RobotPose]
        if game.penalized(me.team, me.number):
            bb[MotionRequest] = MotionRequest(MotionType.STAND)
            return
        own_kickoff = game.kickoff_team == me.team
        bb[MotionRequest] = decide(me.number, game.phase, own_kickoff,
                                   Pose2D(pose.x, pose.y, pose.theta), bb[BallModel],
                                   bb[FrameInfo].time, self.tuning)
