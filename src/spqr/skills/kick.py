"""Kicking: which kick, where the ball must lie for it, the aim, and the way into the window."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

from spqr.field import Pose2D
from spqr.representations.modeling import BallModel
from spqr.representations.motion import KickType, MotionRequest, MotionType
from spqr.skills.params import SkillParams
from spqr.skills.positions import OPPONENT_GOAL, legal_target
from spqr.skills.windows import KickWindow, kick_windows


@dataclass(frozen=True, slots=True)
class KickLine:
    """The kick to make and where the ball must lie for it: `y` mm left of the robot's axis
    (within `lateral`), `x_min`..`x_max` mm ahead (robot frame)."""

    kick: KickType
    y: float
    lateral: float
    x_min: float
    x_max: float

    def ready(self, lx: float, ly: float, heading_error: float, params: SkillParams) -> bool:
        """The ball (`ly` already beside the line) in the window, the robot aimed."""
        return (abs(heading_error) < params.kick_alignment and abs(ly) < self.lateral
                and self.x_min < lx < self.x_max)


def kick_line(ly: float, params: SkillParams, near_goal: bool) -> KickLine:
    """Near the opponent goal the short kick, else the power kick: with the paw nearer a
    ball `ly` mm left of the axis, or (`centred_power`) the centred one; each inside the
    calibrated window by the margins of `params`."""
    windows = kick_windows(params.calibration)
    if near_goal or params.centred_power:
        kick = KickType.SHORT if near_goal else KickType.FORWARD
        return _inside(kick, windows[kick], params.centred_margin_near,
                       params.centred_margin_far, params.centred_margin_side)
    kick = KickType.FORWARD_LEFT if ly >= 0.0 else KickType.FORWARD_RIGHT
    return _inside(kick, windows[kick], params.paw_margin_near, params.paw_margin_far,
                   params.paw_margin_side)


@lru_cache(maxsize=64)
def _inside(kick: KickType, window: KickWindow, near: float, far: float, side: float) -> KickLine:
    """The kicking line through the window's middle, `near`/`far`/`side` mm inside it; kept
    (a frozen line, the same for the same window and margins: every chasing robot asks
    each frame, and a frozen dataclass of five fields costs ~1 us to build)."""
    return KickLine(kick, window.y_centre, window.half_width - side, window.x_min + near,
                    window.x_max - far)


def near_opponent_goal(ball: BallModel) -> bool:
    return math.hypot(OPPONENT_GOAL[0] - ball.x, ball.y) < 900.0


def final_approach(lx: float, ly: float, heading_error: float, line: KickLine,
                   params: SkillParams, gait: str = "normal") -> MotionRequest | None:
    """Into the kick window from close behind the ball (`ly`: beside the kick's line):
    sidestep the ball onto the line before it is in reach (the body pushes a ball it meets),
    then close in, slowing down into the window's middle; None when not that close."""
    aimed = abs(heading_error) < params.kick_alignment
    if not (aimed and abs(ly) < params.approach_lateral and 0.0 < lx < params.approach_distance + 60.0):
        return None
    forward = max(-60.0, min(160.0, 2.5 * (lx - (line.x_min + line.x_max) / 2)))
    if abs(ly) >= line.lateral and lx < line.x_max + 40.0:
        forward = min(forward, 0.0)
    return MotionRequest(MotionType.WALK, forward, 3.0 * ly, 1.5 * heading_error, gait=gait)


def kick_aim(ball: BallModel, params: SkillParams, may_defend: bool) -> float:
    """Towards the opponent goal; towards the field centre when the spot behind the ball is
    off limits (a ball on a line or in a corner, or in the own penalty area)."""
    goal_dir = math.atan2(OPPONENT_GOAL[1] - ball.y, OPPONENT_GOAL[0] - ball.x)
    bx = ball.x - math.cos(goal_dir) * params.approach_distance
    by = ball.y - math.sin(goal_dir) * params.approach_distance
    lx, ly = legal_target(bx, by, params, may_defend)
    if math.hypot(lx - bx, ly - by) < 50.0:
        return goal_dir
    return math.atan2(-ball.y, -ball.x)


def approach_point(pose: Pose2D, ball: BallModel, goal_dir: float, params: SkillParams,
                   lateral: float = 0.0) -> tuple[float, float]:
    """A point behind the ball on the goal line of fire, `lateral` mm to its right so that
    the ball lies that far left of the robot's axis (in front of a paw); swing wide when on
    the wrong side."""
    behind_x = ball.x - math.cos(goal_dir) * params.approach_distance + math.sin(goal_dir) * lateral
    behind_y = ball.y - math.sin(goal_dir) * params.approach_distance - math.cos(goal_dir) * lateral
    ahead = (pose.x - ball.x) * math.cos(goal_dir) + (pose.y - ball.y) * math.sin(goal_dir)
    if ahead > -120.0:  # robot level with or in front of the ball: go around it
        across = (pose.y - ball.y) * math.cos(goal_dir) - (pose.x - ball.x) * math.sin(goal_dir)
        side = 1.0 if across > 0 else -1.0
        behind_x -= math.sin(goal_dir) * side * 250.0 + math.cos(goal_dir) * 150.0
        behind_y += math.cos(goal_dir) * side * 250.0 - math.sin(goal_dir) * 150.0
    return behind_x, behind_y
