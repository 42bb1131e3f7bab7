"""Rule guards: the last word on a plan-playing robot's legs, keeping it out of the fouls the
referee calls whatever the running action asks (issue #18 item 6: one 20-minute match had
33 penalties: ball holding, pushing the keeper, illegal defender, leaving the field).

The actions aim at legal targets, but a robot gets there through walks that cross lines, a
ball it cannot see under its chin, and a pose estimate some 100-200 mm off near a line; the
guards act on what the robot believes, each frame, after the action:

- **ball holding** (ball in the chin region > 3 s): the believed ball has been in front of the
  chest for `HOLD_LIMIT` s without a kick: step back until it is clear (the referee ends a
  hold once the ball has been out of the region for 0.25 s);
- **leaving the field**: no velocity outwards within `LINE_GUARD` mm of a line;
- **illegal defender**: a field player that may not defend (not the striker) walks out of
  its own penalty area at once;
- **goalkeeper pushing** (touching the keeper in its own area for 0.5 s): in the opponent's
  penalty area, no walking into an opponent seen close ahead;
- **teammates**: a robot that is not the striker does not walk into a teammate seen close
  ahead (pushed from the side for 0.8 s a robot falls; teammates caused most falls).
"""

from __future__ import annotations

import math

from spqr.deliberation.soccer.world import SoccerWorld
from spqr.field import FIELD
from spqr.representations.coordination import Role
from spqr.representations.motion import MotionRequest, MotionType
from spqr.representations.percepts import SeenRobot
from spqr.skills.positions import legal_target
from spqr.skills.walk import walk_to

HOLD_LIMIT = 1.5     # s with the ball in front of the chest before stepping back (rule: 3 s)
LINE_GUARD = 200.0   # mm inside a line where walking outwards stops
AREA_MARGIN = 60.0   # mm around the own penalty area that counts as inside
CONTACT = (320.0, 200.0)  # mm ahead and beside an opponent that walking forward would push
STEP_BACK = 150.0    # mm/s


def guard(request: MotionRequest, w: SoccerWorld, robots: list[SeenRobot]) -> MotionRequest:
    """`request` made legal for this frame (the same object, changed, or a new one)."""
    if request.motion in (MotionType.KICK, MotionType.BLOCK) or w.motion.busy:
        return request
    if w.holding_for() > HOLD_LIMIT:
        request = _keep_head(MotionRequest(MotionType.WALK, -STEP_BACK, 0.0, 0.0, gait=w.gait),
                             request)
    elif not w.may_defend and _in_own_area(w.pose.x, w.pose.y):
        x, y = legal_target(w.pose.x, w.pose.y, w.params)
        request = _keep_head(walk_to(w.pose, x, y, gait=w.gait), request)
    elif request.motion is MotionType.WALK and _blocked_ahead(w, robots):
        request.vx = min(request.vx, 0.0)
    if request.motion is MotionType.WALK:
        request.vx, request.vy = _inside_lines(w, request.vx, request.vy)
    return request


def _keep_head(new: MotionRequest, old: MotionRequest) -> MotionRequest:
    new.head_tilt, new.head_pan, new.head_nod = old.head_tilt, old.head_pan, old.head_nod
    return new


def _in_own_area(x: float, y: float) -> bool:
    return (x < -FIELD.half_length + FIELD.penalty_area_depth + AREA_MARGIN
            and abs(y) < FIELD.penalty_area_width / 2 + AREA_MARGIN)


def _in_opponent_area(x: float, y: float) -> bool:
    return (x > FIELD.half_length - FIELD.penalty_area_depth - AREA_MARGIN
            and abs(y) < FIELD.penalty_area_width / 2 + AREA_MARGIN)


def _blocked_ahead(w: SoccerWorld, robots: list[SeenRobot]) -> bool:
    """Walking forward would push the opponent keeper (in its area) or, but for the striker,
    a teammate."""
    keeper_area = _in_opponent_area(w.pose.x, w.pose.y)
    yields = w.role is not Role.STRIKER
    ahead, side = CONTACT
    return any(0.0 < r.x < ahead and abs(r.y) < side
               and (yields if r.team is w.team else keeper_area) for r in robots)


def _inside_lines(w: SoccerWorld, vx: float, vy: float) -> tuple[float, float]:
    """The walk (robot frame) without its component out of the field near a line."""
    c, s = math.cos(w.pose.theta), math.sin(w.pose.theta)
    fx, fy = vx * c - vy * s, vx * s + vy * c
    if abs(w.pose.x) > FIELD.half_length - LINE_GUARD and fx * w.pose.x > 0.0:
        fx = 0.0
    if abs(w.pose.y) > FIELD.half_width - LINE_GUARD and fy * w.pose.y > 0.0:
        fy = 0.0
    return fx * c + fy * s, -fx * s + fy * c
