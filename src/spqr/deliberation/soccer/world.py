"""What the plans' conditions and actions see and command in one cognition frame.

One `SoccerWorld` per robot lives as long as its plan module: the module refreshes the
inputs each frame, the running actions write the legs' and the head's commands into it, and
the conditions are computed from it (each at most once per frame, on demand).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from spqr.field import Pose2D
from spqr.representations.coordination import Role
from spqr.representations.modeling import BallModel
from spqr.representations.motion import MotionInfo, MotionRequest, MotionType
from spqr.robot.baseline.behavior import OPPONENT_GOAL, BaselineParams, kick_aim, kicking_paw


@dataclass(slots=True)
class SoccerWorld:
    """This frame's inputs (team frame, mm, rad, s) and the commands the actions give."""

    params: BaselineParams = field(default_factory=BaselineParams)
    number: int = 1
    role: Role = Role.NONE
    pose: Pose2D = field(default_factory=lambda: Pose2D(0.0, 0.0, 0.0))
    ball: BallModel = field(default_factory=BallModel)
    motion: MotionInfo = field(default_factory=MotionInfo)
    time: float = 0.0
    legs: MotionRequest | None = None     # what the legs action asks this frame
    head: tuple[float, float, float] | None = None   # tilt, pan, nod asked by the head action
    legs_busy: bool = False               # a legs action is running (head actions follow it)

    def new_frame(self, pose: Pose2D, ball: BallModel, motion: MotionInfo, time: float,
                  role: Role) -> None:
        self.pose, self.ball, self.motion, self.time, self.role = pose, ball, motion, time, role
        self.legs, self.head = None, None

    @property
    def gait(self) -> str:
        return "goalkeeper" if self.role is Role.GOALKEEPER else "normal"

    def ball_local(self) -> tuple[float, float]:
        return self.pose.to_local(self.ball.x, self.ball.y)

    def aim(self) -> float:
        """Where a kick should send the ball (kick_aim: the goal, or the centre from a line)."""
        return kick_aim(self.ball, self.params, may_defend=self.may_defend)

    @property
    def may_defend(self) -> bool:
        """The one field player allowed into its own penalty area beside the keeper."""
        return self.role in (Role.STRIKER, Role.GOALKEEPER)

    def kick_offset(self) -> tuple[float, float, float]:
        """Ball ahead (mm), ball beside the kicking line of the paw nearer it (mm), heading
        error to the aim (rad)."""
        lx, ly = self.ball_local()
        heading_error = math.remainder(self.aim() - self.pose.theta, math.tau)
        return lx, ly - kicking_paw(ly, self.params), heading_error

    def paw(self) -> float:
        """The kicking line (mm left of the robot's axis) of the paw nearer the ball."""
        return kicking_paw(self.ball_local()[1], self.params)

    def near_opponent_goal(self) -> bool:
        return math.hypot(OPPONENT_GOAL[0] - self.ball.x, self.ball.y) < 900.0

    def command(self) -> MotionRequest:
        """The frame's motion request: the legs action's (standing when none runs), with
        the head action's angles."""
        request = self.legs or MotionRequest(MotionType.STAND, gait=self.gait)
        if self.head is not None:
            request.head_tilt, request.head_pan, request.head_nod = self.head
        return request
