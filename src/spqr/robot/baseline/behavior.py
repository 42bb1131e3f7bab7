"""The baseline's decisions: kick-off positions, chasing and kicking, goalkeeping, head."""

from __future__ import annotations

import math
from dataclasses import dataclass

from spqr.field import FIELD, Pose2D, normalize_angle
from spqr.representations.game import GamePhase
from spqr.representations.modeling import BallModel
from spqr.representations.motion import BlockType, KickType, MotionRequest, MotionType
from spqr.robot.baseline.head import look_at
from spqr.robot.baseline.walk import walk_to

# Aim inside the goal, not at its line: a ball on the goal line still has a forward aim.
OPPONENT_GOAL = (FIELD.half_length + FIELD.goal_depth / 2, 0.0)
OWN_GOAL = (-FIELD.half_length, 0.0)


@dataclass(frozen=True, slots=True)
class BaselineParams:
    """Distances in mm, angles in rad."""

    approach_distance: float = 260.0  # ball centre to robot centre where the final approach starts
    # Kick windows as measured in MuJoCo (configs/motion_calibration.toml), each kicked inside
    # with room for the body's drift until contact. The power kick is the one-paw kick of the
    # paw nearer the ball (forward_left / forward_right: x 110-160, y +-50..80, 1.07 m/s);
    # kick_y = 0 takes the centred chest kick instead (forward: x 130-160, y -50..50,
    # 0.92 m/s; with kick_x 138-155 and kick_lateral 30 it scored 4.0 goals per 2 x 10 min
    # baseline match against 9.5 for the faster, less straight paw kicks, seeds 1-6).
    kick_x_min: float = 120.0  # kick when the ball centre is this far ahead (mm, robot frame)
    kick_x_max: float = 145.0
    kick_lateral: float = 8.0  # ball offset from the kicking line accepted for a kick
    kick_y: float = 65.0  # the kicking line: mm left (and right) of the axis, in front of a paw
    # The short kick near the opponent goal is centred (short: x 130-160, y -50..50).
    short_x_min: float = 138.0
    short_x_max: float = 155.0
    short_lateral: float = 30.0
    kick_memory: float = 1.5  # s: kick only at a ball seen this recently
    kick_alignment: float = 0.25  # heading error to the goal accepted for a kick
    approach_lateral: float = 60.0  # ball offset from the kicking line the final approach fixes
    keeper_radius: float = 350.0  # goalkeeper's arc around its goal centre
    keeper_clear_distance: float = 400.0  # ball this close to the keeper: clear it
    block_distance: float = 700.0  # a fast ball this close: block
    block_speed: float = 600.0  # mm/s towards the goal that counts as a shot
    box_margin: float = 220.0  # field players keep this far out of their own penalty area
    line_margin: float = 120.0  # and this far inside the field lines


KICKOFF_OWN = {1: (-2550.0, 0.0), 2: (-250.0, 0.0), 3: (-1300.0, -500.0), 4: (-700.0, 800.0)}
KICKOFF_THEIRS = {1: (-2550.0, 0.0), 2: (-600.0, 0.0), 3: (-1400.0, -500.0), 4: (-1000.0, 800.0)}


def decide(number: int, phase: GamePhase, own_kickoff: bool, pose: Pose2D, ball: BallModel,
           time: float, params: BaselineParams = BaselineParams()) -> MotionRequest:
    """One cognition frame's motion request for player `number` (1 = goalkeeper)."""
    gait = "goalkeeper" if number == 1 else "normal"
    if phase is GamePhase.READY:
        x, y = (KICKOFF_OWN if own_kickoff else KICKOFF_THEIRS)[number]
        request = walk_to_position(pose, x, y, 0.0, gait)
    elif phase is not GamePhase.PLAYING:
        request = MotionRequest(MotionType.STAND, gait=gait)
    elif number == 1:
        request = goalkeeper(pose, ball, params)
    else:
        request = field_player(number, pose, ball, params)
    return with_head(request, pose, ball, time)


def walk_to_position(pose: Pose2D, x: float, y: float, heading: float, gait: str) -> MotionRequest:
    there = math.hypot(x - pose.x, y - pose.y) < 80.0
    if there and abs(normalize_angle(heading - pose.theta)) < 0.15:
        return MotionRequest(MotionType.STAND, gait=gait)
    return walk_to(pose, x, y, heading, gait=gait)


def field_player(number: int, pose: Pose2D, ball: BallModel, params: BaselineParams
                 ) -> MotionRequest:
    if not ball.known:
        return back_off(pose, ball) or search(pose, ball)
    if not chases(number, ball):
        x, y = legal_target(*home_position(number, ball), params)
        return walk_to(pose, x, y, heading=math.atan2(ball.y - y, ball.x - x))
    aim = kick_aim(ball, params, may_defend=number == 2)
    lx, ly = pose.to_local(ball.x, ball.y)
    if ball.age > params.kick_memory and math.hypot(lx, ly) < 300.0:
        # remembered at the feet, where the camera cannot see it: step back until it can
        return MotionRequest(MotionType.WALK, -100.0, 0.0, 0.0)
    heading_error = normalize_angle(aim - pose.theta)
    line = kick_line(ly, params, near_opponent_goal(ball))
    ly -= line.y  # line the ball up with the kick's line (a paw, or the centre)
    if ball.age < params.kick_memory and line.ready(lx, ly, heading_error, params):
        return MotionRequest(MotionType.KICK, kick=line.kick)
    if (request := final_approach(lx, ly, heading_error, line, params)) is not None:
        return request
    x, y = approach_point(pose, ball, aim, params, lateral=line.y)
    return walk_to(pose, *legal_target(x, y, params, may_defend=number == 2), heading=aim)


@dataclass(frozen=True, slots=True)
class KickLine:
    """The kick to make and where the ball must lie for it: `y` mm left of the robot's axis
    (within `lateral`), `x_min`..`x_max` mm ahead (robot frame)."""

    kick: KickType
    y: float
    lateral: float
    x_min: float
    x_max: float

    def ready(self, lx: float, ly: float, heading_error: float, params: BaselineParams) -> bool:
        """The ball (`ly` already beside the line) in the window, the robot aimed."""
        return (abs(heading_error) < params.kick_alignment and abs(ly) < self.lateral
                and self.x_min < lx < self.x_max)


def kick_line(ly: float, params: BaselineParams, near_goal: bool) -> KickLine:
    """Near the opponent goal the short kick, else the power kick: centred, or (kick_y > 0)
    with the paw nearer a ball `ly` mm left of the axis."""
    if near_goal:
        return KickLine(KickType.SHORT, 0.0, params.short_lateral, params.short_x_min,
                        params.short_x_max)
    if params.kick_y == 0.0:
        kick, y = KickType.FORWARD, 0.0
    elif ly >= 0.0:
        kick, y = KickType.FORWARD_LEFT, params.kick_y
    else:
        kick, y = KickType.FORWARD_RIGHT, -params.kick_y
    return KickLine(kick, y, params.kick_lateral, params.kick_x_min, params.kick_x_max)


def near_opponent_goal(ball: BallModel) -> bool:
    return math.hypot(OPPONENT_GOAL[0] - ball.x, ball.y) < 900.0


def final_approach(lx: float, ly: float, heading_error: float, line: KickLine,
                   params: BaselineParams, gait: str = "normal") -> MotionRequest | None:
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


def kick_aim(ball: BallModel, params: BaselineParams, may_defend: bool) -> float:
    """Towards the opponent goal; towards the field centre when the spot behind the ball is
    off limits (a ball on a line or in a corner, or in the own penalty area)."""
    goal_dir = math.atan2(OPPONENT_GOAL[1] - ball.y, OPPONENT_GOAL[0] - ball.x)
    bx = ball.x - math.cos(goal_dir) * params.approach_distance
    by = ball.y - math.sin(goal_dir) * params.approach_distance
    lx, ly = legal_target(bx, by, params, may_defend)
    if math.hypot(lx - bx, ly - by) < 50.0:
        return goal_dir
    return math.atan2(-ball.y, -ball.x)


def back_off(pose: Pose2D, ball: BallModel, gait: str = "normal") -> MotionRequest | None:
    """A ball lost at the robot's feet is under the camera, where no head angle sees it: step
    back until it is in view (None when it was last seen farther away)."""
    lx, ly = pose.to_local(ball.x, ball.y)
    if math.hypot(lx, ly) < 250.0 and abs(ly) < 150.0 and lx > -50.0:
        return MotionRequest(MotionType.WALK, -100.0, 0.0, 0.0, gait=gait)
    return None


def search(pose: Pose2D, ball: BallModel) -> MotionRequest:
    """Lost ball: stand and look around (it is often close), turn a full circle, then walk
    to where it was last seen, or to the centre once that memory is old."""
    if ball.age < 5.5:
        return MotionRequest(MotionType.STAND)
    if ball.age < 13.0:
        lx, ly = pose.to_local(ball.x, ball.y)
        clockwise = math.atan2(ly, lx) < -0.5  # keep one direction unless it was clearly right
        return MotionRequest(MotionType.WALK, 0.0, 0.0, -0.8 if clockwise else 0.8)
    params = BaselineParams()
    x, y = legal_target(ball.x, ball.y, params, may_defend=True) if ball.age < 25.0 else (0.0, 0.0)
    if math.hypot(x - pose.x, y - pose.y) < 300.0:
        return MotionRequest(MotionType.WALK, 0.0, 0.0, 0.8)
    return walk_to(pose, x, y)


def chases(number: int, ball: BallModel) -> bool:
    """Player 2 always chases; 3 chases in its own half; 4 in the opponent half."""
    if number == 2:
        return True
    return ball.x < 0.0 if number == 3 else ball.x > 0.0


def home_position(number: int, ball: BallModel) -> tuple[float, float]:
    if number == 3:  # defender: between ball and own goal
        return max(-1700.0, min(-400.0, ball.x - 1200.0)), 0.4 * ball.y
    return max(-600.0, ball.x - 800.0), (-700.0 if ball.y > 0 else 700.0)  # supporter


def approach_point(pose: Pose2D, ball: BallModel, goal_dir: float, params: BaselineParams,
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


def legal_target(x: float, y: float, params: BaselineParams, may_defend: bool = False
                 ) -> tuple[float, float]:
    """A field player's target kept inside the lines and, unless it `may_defend` (the one
    player allowed beside the goalkeeper), out of its own penalty area: leaving the field
    and a third robot in the own penalty area are penalties."""
    x = max(-FIELD.half_length + params.line_margin, min(FIELD.half_length - params.line_margin, x))
    y = max(-FIELD.half_width + params.line_margin, min(FIELD.half_width - params.line_margin, y))
    front = -FIELD.half_length + FIELD.penalty_area_depth + params.box_margin
    if not may_defend and x < front and abs(y) < FIELD.penalty_area_width / 2 + params.box_margin:
        return front, y
    return x, y


def goalkeeper(pose: Pose2D, ball: BallModel, params: BaselineParams) -> MotionRequest:
    gx, gy = OWN_GOAL
    if not ball.known:
        if ball.age > 10.0:  # long lost: it may be behind the keeper, in its own goal area
            return MotionRequest(MotionType.WALK, 0.0, 0.0, 0.8, gait="goalkeeper")
        return (back_off(pose, ball, "goalkeeper")
                or walk_to_position(pose, gx + params.keeper_radius, 0.0, 0.0, "goalkeeper"))
    lx, ly = pose.to_local(ball.x, ball.y)
    if ball.vx < -params.block_speed and math.hypot(lx, ly) < params.block_distance and lx > 0:
        cross_y = ball.y + ball.vy * (gx - ball.x) / ball.vx
        block = BlockType.LEFT if cross_y - pose.y > 120 else (
            BlockType.RIGHT if cross_y - pose.y < -120 else BlockType.CENTER)
        return MotionRequest(MotionType.BLOCK, block=block, gait="goalkeeper")
    line = kick_line(ly, params, near_goal=False)
    if math.hypot(lx, ly) < params.keeper_clear_distance and line.ready(lx, ly - line.y, 0.0, params):
        return MotionRequest(MotionType.KICK, kick=line.kick, gait="goalkeeper")
    x, y = guard_position(ball, params)
    if math.hypot(ball.x - gx, ball.y - gy) < 900.0 and ball.x > pose.x:  # go out and clear
        x, y = approach_point(pose, ball, 0.0, params, lateral=line.y)
    return walk_to(pose, x, y, heading=math.atan2(ball.y - pose.y, ball.x - pose.x),
                   gait="goalkeeper")


def guard_position(ball: BallModel, params: BaselineParams) -> tuple[float, float]:
    """The goalkeeper's spot: on the line from its goal centre to the ball, on an arc."""
    gx, gy = OWN_GOAL
    angle = max(-1.2, min(1.2, math.atan2(ball.y - gy, ball.x - gx)))
    return gx + params.keeper_radius * math.cos(angle), gy + params.keeper_radius * math.sin(angle)


def with_head(request: MotionRequest, pose: Pose2D, ball: BallModel, time: float) -> MotionRequest:
    """Look at the ball when it is known; else sweep side to side, far, near, then at the
    feet (a ball under the chin, common in a crowd, is below the near view)."""
    if ball.known:
        request.head_tilt, request.head_pan, request.head_nod = look_at(*pose.to_local(ball.x, ball.y))
    else:
        request.head_pan = 1.4 * math.sin(2.0 * time)
        request.head_tilt, request.head_nod = SCAN_VIEWS[int(time / math.pi) % len(SCAN_VIEWS)]
    return request


SCAN_VIEWS = ((0.0, 0.15), (-0.5, 0.0), (-1.1, 0.0))  # (tilt, nod) rad: far, near, feet
