"""A lost ball: step back from one under the camera, look around, go where it was."""

from __future__ import annotations

import math

from spqr.field import Pose2D
from spqr.representations.modeling import BallModel
from spqr.representations.motion import MotionRequest, MotionType
from spqr.skills.params import DEFAULT_SKILLS, SkillParams
from spqr.skills.positions import legal_target
from spqr.skills.walk import walk_to


def back_off(pose: Pose2D, ball: BallModel, gait: str = "normal",
             reach: float = 250.0) -> MotionRequest | None:
    """A ball lost at the robot's feet is under the camera, where no head angle sees it: step
    back until it is in view (None when it was last seen farther away than `reach` mm)."""
    lx, ly = pose.to_local(ball.x, ball.y)
    if math.hypot(lx, ly) < reach and abs(ly) < 150.0 and lx > -50.0:
        return MotionRequest(MotionType.WALK, -100.0, 0.0, 0.0, gait=gait)
    return None


def search(pose: Pose2D, ball: BallModel, params: SkillParams = DEFAULT_SKILLS) -> MotionRequest:
    """Lost ball: stand and look around (it is often close), turn a full circle, then walk
    to where it was last seen, or to the centre once that memory is old."""
    if ball.age < 5.5:
        return MotionRequest(MotionType.STAND)
    if ball.age < 13.0:
        lx, ly = pose.to_local(ball.x, ball.y)
        clockwise = math.atan2(ly, lx) < -0.5  # keep one direction unless it was clearly right
        return MotionRequest(MotionType.WALK, 0.0, 0.0, -0.8 if clockwise else 0.8)
    x, y = legal_target(ball.x, ball.y, params, may_defend=True) if ball.age < 25.0 else (0.0, 0.0)
    if math.hypot(x - pose.x, y - pose.y) < 300.0:
        return MotionRequest(MotionType.WALK, 0.0, 0.0, 0.8)
    return walk_to(pose, x, y)
