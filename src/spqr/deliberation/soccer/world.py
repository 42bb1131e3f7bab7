"""What the plans' conditions and actions see and command in one cognition frame.

One `SoccerWorld` per robot lives as long as its plan module: the module refreshes the
inputs each frame, the running actions write the legs' and the head's commands into it, and
the conditions are computed from it (each at most once per frame, on demand).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from spqr.deliberation.soccer.keeper_watch import KeeperWatch
from spqr.field import FIELD, Pose2D
from spqr.representations.coordination import Role, TeamBall
from spqr.representations.game import TeamColor
from spqr.representations.modeling import BALL_MEMORY, BallModel
from spqr.representations.motion import MotionInfo, MotionRequest, MotionType
from spqr.representations.percepts import SeenRobot
from spqr.skills import SkillParams
from spqr.skills.kick import KickLine, kick_aim, kick_line, near_opponent_goal

HOLD_ZONE = (0.0, 260.0, 120.0)  # mm ahead (from, to) and beside: the chin region, with margins
TEAMMATE_AT_BALL = 700.0   # mm: a teammate seen this close to the ball, and nearer it, plays it
TEAMMATE_MEMORY = 1.5      # s a teammate seen at the ball counts (percepts come and go)
AREA_MARGIN = 60.0         # mm around the own penalty area that counts as inside
MAX_IN_AREA = 2            # robots of a team in its own penalty area (the keeper counts)
PLACED_MEMORY = 15.0       # s the centre spot, where a goal puts the ball, counts as reported


def in_hold_zone(lx: float, ly: float) -> bool:
    """A ball this far ahead and beside the robot may be in its chin region (the referee's:
    40-185 mm ahead, 60 mm beside)."""
    near, far, side = HOLD_ZONE
    return near < lx < far and abs(ly) < side


def in_own_area(x: float, y: float) -> bool:
    """Inside the own penalty area, or within `AREA_MARGIN` of it (team frame)."""
    return (x < -FIELD.half_length + FIELD.penalty_area_depth + AREA_MARGIN
            and abs(y) < FIELD.penalty_area_width / 2 + AREA_MARGIN)


POST_CLEARANCE = 150.0     # mm beside a post that a ball kicked out over the own goal line passes
LINE_GUARD = 200.0         # mm inside a line where the guards stop walking outwards
MOUTH_GUARD = 80.0         # mm inside a goal line where they stop a robot playing a ball by it
REACH_MARGIN = 40.0        # mm a spot behind the ball keeps inside the guard (the walk overshoots)


def by_own_goal_line(ball: BallModel, params: SkillParams) -> bool:
    """A ball within the approach distance of the own goal line, beside the mouth or inside
    the field (team frame): from the field no robot gets behind it to kick it away from the
    line (`kick_aim`'s spots behind it lie beyond the line); only the keeper plays it, over
    or along the line (`SoccerWorld.aim`). One on the line before the mouth is not: pressed,
    it goes in."""
    return (ball.x < -FIELD.half_length + params.approach_distance
            and (beside_own_mouth(ball) or ball.x > -FIELD.half_length))


def near_own_line(ball: BallModel, params: SkillParams) -> bool:
    """A ball within the penalty area's width so near the own goal line that the spot behind
    it on `kick_aim` may lie beyond the line guard: it needs a steeper aim (`off_own_line`).
    Beside the area the robots play as before (`kick_aim`, for the keeper `by_own_goal_line`)."""
    return (ball.x < -FIELD.half_length + LINE_GUARD + REACH_MARGIN + params.approach_distance
            and abs(ball.y) < FIELD.penalty_area_width / 2)


def beside_own_mouth(ball: BallModel) -> bool:
    """Far enough beside the own goal mouth that a ball kicked out over the line passes the post."""
    return abs(ball.y) > FIELD.goal_width / 2 + POST_CLEARANCE


def off_own_line(ball: BallModel, aim: float, params: SkillParams, guard: float) -> float | None:
    """An aim from a ball near the own goal line whose spot behind the ball (the paw on the
    field side) lies `guard` + `REACH_MARGIN` inside the line, where the robot may walk:
    away from the goal's middle, as little off `aim` into the side as that allows, at most
    along the line; None when `aim`'s own spot is in reach. Development seed 3 stalled 35 s
    with a ball resting 326 mm inside the line before the mouth: `kick_aim`'s spot lay
    beyond the line guard, the striker stood at the guard beside the ball, the keeper behind it."""
    lateral = abs(kick_line(1.0, params, False).y)
    room = ball.x + FIELD.half_length - guard - REACH_MARGIN
    if ball.x - params.approach_distance * math.cos(aim) - lateral * abs(math.sin(aim)) >= \
            -FIELD.half_length + guard + REACH_MARGIN:
        return None
    reach = math.hypot(params.approach_distance, lateral)
    steepness = (math.acos(max(-1.0, min(1.0, room / reach)))
                 - math.atan2(lateral, params.approach_distance))
    return math.copysign(max(0.0, min(math.pi / 2, steepness)), ball.y)


def by_side_line(ball: BallModel) -> bool:
    """A ball within `LINE_GUARD` of a side line, away from the goal lines: on every aim
    into the field (`kick_aim`'s, the goal or the centre) the spot behind it lies beyond
    the line guard. It is played along the line towards the opponent goal, the paw on the
    line side, from `MOUTH_GUARD` of the line (`guards`): on development seed 3 (the test
    match of `test_soccer_team` with the keeper's own start lag) a ball resting 9 mm inside
    a side line lay 35 s with the striker standing 350 mm from it at the line guard."""
    return (abs(ball.y) > FIELD.half_width - LINE_GUARD
            and abs(ball.x) < FIELD.half_length - LINE_GUARD)


IN_PLAY = FIELD.line_width / 2 + FIELD.ball_radius  # mm beyond a line's middle: still in play


def on_field(ball: BallModel) -> BallModel:
    """The ball where it can still be in play: one believed farther out (a prediction
    carried on past a line, an estimate's error) is taken at the edge. The edge is the
    referee's, the whole ball beyond the line (`IN_PLAY`), not the line: a ball resting on
    the goal line, believed on the line's middle, drew short kicks that missed it by 40 mm,
    15-20 times over 40 s on development seeds 6 and 9 of the lighting challenge."""
    edge_x, edge_y = FIELD.half_length + IN_PLAY, FIELD.half_width + IN_PLAY
    x = max(-edge_x, min(edge_x, ball.x))
    y = max(-edge_y, min(edge_y, ball.y))
    return ball if (x, y) == (ball.x, ball.y) else dataclasses.replace(ball, x=x, y=y)


@dataclass(slots=True)
class SoccerWorld:
    """This frame's inputs (team frame, mm, rad, s) and the commands the actions give."""

    params: SkillParams = field(default_factory=SkillParams)
    number: int = 1
    role: Role = Role.NONE
    pose: Pose2D = field(default_factory=lambda: Pose2D(0.0, 0.0, 0.0))
    ball: BallModel = field(default_factory=BallModel)
    motion: MotionInfo = field(default_factory=MotionInfo)
    time: float = 0.0
    legs: MotionRequest | None = None     # what the legs action asks this frame
    head: tuple[float, float, float] | None = None   # tilt, pan, nod asked by the head action
    legs_busy: bool = False               # a legs action is running (head actions follow it)
    team_ball: TeamBall | None = None     # the team's freshest ball, when the team talks
    pass_target: tuple[float, float] | None = None   # where a pass goes, during a pass play
    supporter: int | None = None          # the teammate playing supporter, if one is live
    last_pass: float = -1e9               # when the last pass play started
    team: TeamColor | None = None
    at_ball_since: float | None = None    # since when the ball is believed under the chin
    teammate_at_ball_seen: float = -1e9   # when a teammate was last seen playing the ball
    teammates: list[tuple[int, float, float, bool]] = field(default_factory=list)  # messages'
    keeper: int | None = None             # the teammate playing goalkeeper
    seen_off_carpet: bool = False         # the ball was last seen beyond the carpet
    placed_at: float | None = None        # when a goal put the ball on the centre spot
    opponent_keeper: KeeperWatch = field(default_factory=KeeperWatch)

    def new_frame(self, pose: Pose2D, ball: BallModel, motion: MotionInfo, time: float,
                  role: Role, team_ball: TeamBall | None = None) -> None:
        self.pose, self.motion, self.time, self.role = pose, motion, time, role
        self.ball = self.in_play(ball)
        self.team_ball = team_ball
        self.legs, self.head = None, None
        if self.ball.known and in_hold_zone(*self.ball_local()):
            self.at_ball_since = time if self.at_ball_since is None else self.at_ball_since
        else:
            self.at_ball_since = None

    def in_play(self, ball: BallModel) -> BallModel:
        """The believed ball as the plans play it (`on_field`). A ball last *seen* beyond the
        carpet is no ball in play, but a false one (the vision's ghosts appear anywhere in
        view: the lighting challenge's striker chased ones 1-1.5 m off the field, into
        leaving it, on development seeds 2 and 12): not known until the ball is seen again.
        A ball predicted rolling out, last seen inside, is still played at the edge."""
        if self.placed_at is not None:
            if self.time - ball.age < self.placed_at:  # last seen before the referee moved it
                return dataclasses.replace(ball, age=max(ball.age, BALL_MEMORY))
            self.placed_at = None
        if ball.age == 0.0:  # seen this frame
            self.seen_off_carpet = not FIELD.carpet.contains(ball.x, ball.y)
        if self.seen_off_carpet:
            return dataclasses.replace(ball, age=max(ball.age, BALL_MEMORY))
        return on_field(ball)

    def with_ball(self, ball: BallModel) -> SoccerWorld:
        """This world believing `ball` (a teammate's): where the actions would play it from."""
        return dataclasses.replace(self, ball=ball)

    def see_robots(self, robots: list[SeenRobot]) -> None:
        """Note the opponent keeper seen, and a teammate seen nearer the ball than this robot
        and close to it (robot frame)."""
        self.opponent_keeper.see(robots, self.pose, self.team, self.time, self.ball)
        if not self.ball.known:
            return
        lx, ly = self.ball_local()
        mine = math.hypot(lx, ly)
        for r in robots:
            theirs = math.hypot(r.x - lx, r.y - ly)
            if r.team is self.team and theirs < min(TEAMMATE_AT_BALL, mine):
                self.teammate_at_ball_seen = self.time
                return

    def teammate_at_ball(self) -> bool:
        """A teammate plays the ball (seen at it within `TEAMMATE_MEMORY` s): two robots
        chasing one ball push each other over (teammates caused 7 of 8 falls in a probe)."""
        return self.time - self.teammate_at_ball_seen < TEAMMATE_MEMORY

    def holding_for(self) -> float:
        """How long the ball has been believed in front of the chest (s), 0 when it is not."""
        return 0.0 if self.at_ball_since is None else self.time - self.at_ball_since

    def ball_placed(self, time: float) -> None:
        """A goal: the referee puts the ball on the centre spot (a kick-off; in the lighting
        challenge play goes on from there). The ball believed where it went in is stale
        until the ball is seen again, and the spot is where to look: the oracle challenger
        lost 5-41 s (median 15) after each goal looking for it where it was, or turning,
        development seeds 1-16."""
        self.placed_at = time

    def reported_ball(self) -> TeamBall | None:
        """Where someone else says the ball is, while this robot has none: the centre spot
        for `PLACED_MEMORY` s after a goal, else a teammate's fresher ball."""
        if (self.placed_at is not None and not self.ball.known
                and self.time - self.placed_at < PLACED_MEMORY):
            return TeamBall(0.0, 0.0, self.time - self.placed_at)
        return self.teammates_ball()

    def teammates_ball(self) -> TeamBall | None:
        """A ball a teammate saw more recently than this robot, while this robot has none."""
        tb = self.team_ball
        if tb is None or self.ball.known or not tb.known or tb.player == self.number:
            return None
        return tb

    @property
    def gait(self) -> str:
        return self.params.keeper_gait if self.role is Role.GOALKEEPER else "normal"

    def ball_local(self) -> tuple[float, float]:
        return self.pose.to_local(self.ball.x, self.ball.y)

    def aim(self) -> float:
        """Where a kick should send the ball: to the pass target during a pass; for the
        keeper, out over its goal line beside the mouth from a ball by that line (the one kick
        within reach: camera tournament seed 110 067 froze 220 s with a ball resting there,
        behind the keeper, and drew six illegal-defender penalties); else kick_aim's (the
        goal, or the centre from a line), steepened off the own line where its spot behind
        the ball is out of reach (`own_line_aim`); along a side line from a ball by it
        (`by_side_line`)."""
        if self.pass_target is not None:
            return math.atan2(self.pass_target[1] - self.ball.y, self.pass_target[0] - self.ball.x)
        if self.keeper_by_own_line() and beside_own_mouth(self.ball):
            return math.pi
        if by_side_line(self.ball):
            return 0.0
        steep = self.own_line_aim()
        return kick_aim(self.ball, self.params, self.may_defend) if steep is None else steep

    def own_line_aim(self) -> float | None:
        """`off_own_line`'s aim for a ball near the own goal line, from the spot the line
        guard lets this robot reach; None where `kick_aim`'s spot is in reach."""
        if not near_own_line(self.ball, self.params):
            return None
        guard = MOUTH_GUARD if self.keeper_by_own_line() else LINE_GUARD
        return off_own_line(self.ball, kick_aim(self.ball, self.params, self.may_defend),
                            self.params, guard)

    @property
    def may_defend(self) -> bool:
        """The one field player allowed into its own penalty area beside the keeper: the
        striker, unless two teammates are in it already (a fallen one beside the keeper made
        the striker coming in the third robot, 6 of 9 penalties in a probe) or the ball lies
        where the keeper clears it (`keeper_clears`)."""
        if self.role is Role.STRIKER:
            return (sum(in_own_area(x, y) for _, x, y, _ in self.teammates) < MAX_IN_AREA
                    and not self.keeper_clears())
        return self.role is Role.GOALKEEPER

    def keeper_clears(self) -> bool:
        """A live teammate keeper, and the ball near the own goal line (`near_own_line`),
        where the keeper goes for it (`ball_dangerous`): the other robot there makes way. On
        development seed 3 the striker stood between ball and line and the keeper came no
        nearer (each walk towards the other within `CLEARANCE` is taken out by the teammate
        guard), and the ball lay there for 35 s."""
        return (self.keeper is not None and self.keeper != self.number and self.ball.known
                and near_own_line(self.ball, self.params))

    def kick_offset(self) -> tuple[float, float, float]:
        """Ball ahead (mm), ball beside the kick's line (mm), heading error to the aim (rad)."""
        lx, ly = self.ball_local()
        heading_error = math.remainder(self.aim() - self.pose.theta, math.tau)
        return lx, ly - self.kick_line().y, heading_error

    def keeper_by_own_line(self) -> bool:
        """The keeper with the ball by its own goal line (`by_own_goal_line`)."""
        return self.role is Role.GOALKEEPER and by_own_goal_line(self.ball, self.params)

    def kick_line(self) -> KickLine:
        """The kick to make here and where the ball must lie for it (`spqr.skills.kick`): the
        paw nearer the ball, or off the own goal line the one on the field side
        (`own_line_aim`: for the other the spot behind the ball lies nearer the line), and
        by a side line the one on the line side."""
        steep = self.own_line_aim()
        if by_side_line(self.ball):
            side = self.ball.y  # the line on the left (+y) facing along it: the left paw
        else:
            side = self.ball_local()[1] if steep is None else math.sin(steep)
        return kick_line(side, self.params, self.near_opponent_goal())

    def near_opponent_goal(self) -> bool:
        return near_opponent_goal(self.ball)

    def command(self) -> MotionRequest:
        """The frame's motion request: the legs action's (standing when none runs), with
        the head action's angles."""
        request = self.legs or MotionRequest(MotionType.STAND, gait=self.gait)
        if self.head is not None:
            request.head_tilt, request.head_pan, request.head_nod = self.head
        return request
