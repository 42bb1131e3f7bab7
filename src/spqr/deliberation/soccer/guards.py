"""Rule guards: the last word on a plan-playing robot's legs, keeping it out of the fouls the
referee calls whatever the running action asks (issue #18 item 6: one 20-minute match had
33 penalties: ball holding, pushing the keeper, illegal defender, leaving the field).

The actions aim at legal targets, but a robot gets there through walks that cross lines, a
ball it cannot see under its chin, and a pose estimate some 100-200 mm off near a line; the
guards act on what the robot believes, each frame, after the action:

- **ball holding** (ball in the chin region > 3 s): the believed ball has been in front of the
  chest for `HOLD_LIMIT` s without a kick: step back until it is clear (the referee ends a
  hold once the ball has been out of the region for 0.25 s);
- **leaving the field**: no velocity outwards within `LINE_GUARD` mm of a line, `MOUTH_GUARD`
  mm before the opponent goal's mouth or while the ball lies by the opponent goal line or
  by the robot's side line
  (leaving needs all four paws beyond the line; with the wider guard a ball resting on the
  goal line was out of reach and the striker dithered before it for minutes);
- **illegal defender**: a field player that may not defend (not the striker, nor the striker
  while two teammates are in the area already) walks out of its own penalty area at once;
- **goalkeeper pushing** (touching the keeper in its own area for 0.5 s): in the opponent's
  penalty area, no walking into an opponent seen close ahead, and no robot walks towards
  the opponent keeper within `CLEARANCE` where it is believed (`keeper_watch`: seen on the
  way in, it is beside the robot and out of view when they touch);
- **teammates**: no robot but the striker walks towards a teammate closer than `CLEARANCE`,
  seen or where its messages put it, and the striker not towards the keeper or a fallen
  teammate (pushed from the side for 0.8 s a robot falls, teammates caused most falls, and
  a fallen robot pressed while getting up is penalized); it slides past instead.
"""

from __future__ import annotations

import math

from spqr.deliberation.soccer.world import (
    LINE_GUARD,
    MOUTH_GUARD,
    SoccerWorld,
    by_own_goal_line,
    by_side_line,
    in_own_area,
)
from spqr.field import FIELD
from spqr.representations.coordination import Role
from spqr.representations.motion import MotionRequest, MotionType
from spqr.representations.percepts import SeenRobot
from spqr.skills.positions import legal_target
from spqr.skills.walk import walk_to

HOLD_LIMIT = 1.5     # s with the ball in front of the chest before stepping back (rule: 3 s)
AREA_MARGIN = 60.0   # mm around the opponent's penalty area that counts as inside
CONTACT = (320.0, 200.0)  # mm ahead and beside an opponent that walking forward would push
CLEARANCE = 350.0    # mm centre to centre: closer, no walking towards a teammate (contact
                     # at 134-240 mm, with the messages' pose errors of ~70 mm)
STEP_BACK = 150.0    # mm/s


def guard(request: MotionRequest, w: SoccerWorld, robots: list[SeenRobot]) -> MotionRequest:
    """`request` made legal for this frame (the same object, changed, or a new one)."""
    if request.motion in (MotionType.KICK, MotionType.BLOCK) or w.motion.busy:
        return request
    if w.holding_for() > HOLD_LIMIT:
        request = _keep_head(MotionRequest(MotionType.WALK, -STEP_BACK, 0.0, 0.0, gait=w.gait),
                             request)
    elif not w.may_defend and in_own_area(w.pose.x, w.pose.y):
        x, y = legal_target(w.pose.x, w.pose.y, w.params)
        request = _keep_head(walk_to(w.pose, x, y, gait=w.gait), request)
    elif request.motion is MotionType.WALK and _keeper_ahead(w, robots):
        request.vx = min(request.vx, 0.0)
    if request.motion is MotionType.WALK:
        request.vx, request.vy = _clear_of_teammates(w, robots, request.vx, request.vy)
        request.vx, request.vy = _clear_of_keeper(w, request.vx, request.vy)
        request.vx, request.vy = _inside_lines(w, request.vx, request.vy)
    return request


def _keep_head(new: MotionRequest, old: MotionRequest) -> MotionRequest:
    new.head_tilt, new.head_pan, new.head_nod = old.head_tilt, old.head_pan, old.head_nod
    return new


def _in_opponent_area(x: float, y: float) -> bool:
    return (x > FIELD.half_length - FIELD.penalty_area_depth - AREA_MARGIN
            and abs(y) < FIELD.penalty_area_width / 2 + AREA_MARGIN)


def _keeper_ahead(w: SoccerWorld, robots: list[SeenRobot]) -> bool:
    """Walking forward would push the opponent keeper (an opponent close ahead, in its area)."""
    if not _in_opponent_area(w.pose.x, w.pose.y):
        return False
    ahead, side = CONTACT
    return any(0.0 < r.x < ahead and abs(r.y) < side and r.team is not w.team for r in robots)


def _clear_of_teammates(w: SoccerWorld, robots: list[SeenRobot], vx: float, vy: float
                        ) -> tuple[float, float]:
    """The walk (robot frame) without its component towards each teammate within
    `CLEARANCE`: the ones seen, and the others where their newest message puts them. The
    striker, who plays the ball wherever it is while the others make way, makes way only
    for the keeper and a fallen teammate (pressed while getting up, it is penalized)."""
    if w.role is Role.STRIKER:
        mates = [w.pose.to_local(x, y) for n, x, y, fallen in w.teammates
                 if fallen or n == w.keeper]
    else:
        mates = [(r.x, r.y) for r in robots if r.team is w.team]
        mates += [w.pose.to_local(x, y) for _, x, y, _ in w.teammates]
    return _not_towards(vx, vy, mates)


def _clear_of_keeper(w: SoccerWorld, vx: float, vy: float) -> tuple[float, float]:
    """The walk (robot frame) without its component towards the believed opponent keeper."""
    keeper = w.opponent_keeper.believed(w.time)
    if keeper is None:
        return vx, vy
    return _not_towards(vx, vy, [w.pose.to_local(*keeper)])


def _not_towards(vx: float, vy: float, robots: list[tuple[float, float]]) -> tuple[float, float]:
    """The walk (robot frame) without its component towards each robot within `CLEARANCE`
    (robot frame): it slides past instead."""
    for lx, ly in robots:
        d = math.hypot(lx, ly)
        if 1.0 < d < CLEARANCE:
            towards = (vx * lx + vy * ly) / d
            if towards > 0.0:
                vx, vy = vx - towards * lx / d, vy - towards * ly / d
    return vx, vy


def _inside_lines(w: SoccerWorld, vx: float, vy: float) -> tuple[float, float]:
    """The walk (robot frame) without its component out of the field near a line."""
    c, s = math.cos(w.pose.theta), math.sin(w.pose.theta)
    fx, fy = vx * c - vy * s, vx * s + vy * c
    if abs(w.pose.x) > FIELD.half_length - _goal_line_guard(w) and fx * w.pose.x > 0.0:
        fx = 0.0
    if abs(w.pose.y) > FIELD.half_width - _side_line_guard(w) and fy * w.pose.y > 0.0:
        fy = 0.0
    return fx * c + fy * s, -fx * s + fy * c


def _side_line_guard(w: SoccerWorld) -> float:
    """How far inside a side line walking outwards stops: `MOUTH_GUARD` while the ball is
    believed by that line (`by_side_line`: it is played along the line from there), else
    `LINE_GUARD`."""
    near = w.ball.known and by_side_line(w.ball) and w.ball.y * w.pose.y > 0.0
    return MOUTH_GUARD if near else LINE_GUARD


def _goal_line_guard(w: SoccerWorld) -> float:
    """How far inside a goal line walking outwards stops: `MOUTH_GUARD` at the opponent's
    line while the ball is believed before the mouth, or within `LINE_GUARD` of that line
    anywhere between the side lines (to play a ball there the robot must stand closer than LINE_GUARD: a
    ball 30-100 mm inside the line beside the mouth held the oracle challenger before it for
    106 and 158 s of its 3 minutes, development seeds 8 and 15); for the keeper at its own
    line, `MOUTH_GUARD` while the ball lies by it (it kicks that ball over or along the
    line, `SoccerWorld.aim`); else `LINE_GUARD` (`SoccerWorld.own_line_aim` aims from a spot
    inside it)."""
    if not w.ball.known:
        return LINE_GUARD
    if w.pose.x <= 0.0:
        keeper_clears = w.role is Role.GOALKEEPER and by_own_goal_line(w.ball, w.params)
        return MOUTH_GUARD if keeper_clears else LINE_GUARD
    before_mouth = abs(w.ball.y) < FIELD.goal_width / 2
    on_the_line = w.ball.x > FIELD.half_length - LINE_GUARD and abs(w.ball.y) < FIELD.half_width
    return MOUTH_GUARD if before_mouth or on_the_line else LINE_GUARD
