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
  penalty area, no walking towards an opponent seen within `CONTACT`, nor towards one
  seen in the last 2 s where the keeper stands (`KEEPER_ZONE`: it leaves the camera's view
  as the robot closes in);
- **teammates**: a robot that is not the striker does not walk towards a teammate seen within
  `CONTACT` (pushed from the side for 0.8 s a robot falls; teammates caused most falls).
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
CONTACT = 350.0      # mm between body centres within which walking towards a robot pushes it
KEEPER_ZONE = (450.0, 600.0)  # mm from the opponent goal line, and beside the goal's centre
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
    if request.motion is MotionType.WALK:
        request.vx, request.vy = _not_towards(request.vx, request.vy, _obstacles(w, robots))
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


def _obstacles(w: SoccerWorld, robots: list[SeenRobot]) -> list[tuple[float, float]]:
    """The robots (robot frame) this one must not walk towards: in the opponent's penalty
    area the opponents seen now or lately (the keeper), and but for the striker, teammates."""
    near = [(r.x, r.y) for r in robots if r.team is w.team] if w.role is not Role.STRIKER else []
    if _in_opponent_area(w.pose.x, w.pose.y):
        near += [(r.x, r.y) for r in robots if r.team is not w.team]
        near += [w.pose.to_local(x, y) for x, y, _ in w.opponents if _in_keeper_zone(x, y)]
    return [(x, y) for x, y in near if 1.0 < math.hypot(x, y) < CONTACT]


def _in_keeper_zone(x: float, y: float) -> bool:
    """Where the opponent keeper stands (a remembered opponent elsewhere may have left)."""
    return x > FIELD.half_length - KEEPER_ZONE[0] and abs(y) < KEEPER_ZONE[1]


def _not_towards(vx: float, vy: float, obstacles: list[tuple[float, float]]) -> tuple[float, float]:
    """The walk (robot frame) without its component towards each obstacle."""
    for ox, oy in obstacles:
        d = math.hypot(ox, oy)
        along = (vx * ox + vy * oy) / d
        if along > 0.0:
            vx, vy = vx - along * ox / d, vy - along * oy / d
    return vx, vy


def _inside_lines(w: SoccerWorld, vx: float, vy: float) -> tuple[float, float]:
    """The walk (robot frame) without its component out of the field near a line."""
    c, s = math.cos(w.pose.theta), math.sin(w.pose.theta)
    fx, fy = vx * c - vy * s, vx * s + vy * c
    if abs(w.pose.x) > FIELD.half_length - LINE_GUARD and fx * w.pose.x > 0.0:
        fx = 0.0
    if abs(w.pose.y) > FIELD.half_width - LINE_GUARD and fy * w.pose.y > 0.0:
        fy = 0.0
    return fx * c + fy * s, -fx * s + fy * c
