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


def by_own_goal_line(ball: BallModel, params: SkillParams) -> bool:
    """A ball within the approach distance of the own goal line and beside the goal mouth
    (team frame): from the field no robot gets behind it to kick it away from the line, on
    any aim (`kick_aim`'s spots behind it lie beyond the line)."""
    return (ball.x < -FIELD.half_length + params.approach_distance
            and abs(ball.y) > FIELD.goal_width / 2 + POST_CLEARANCE)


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
        goal, or the centre from a line)."""
        if self.pass_target is not None:
            return math.atan2(self.pass_target[1] - self.ball.y, self.pass_target[0] - self.ball.x)
        if self.role is Role.GOALKEEPER and by_own_goal_line(self.ball, self.params):
            return math.pi
        return kick_aim(self.ball, self.params, may_defend=self.may_defend)

    @property
    def may_defend(self) -> bool:
        """The one field player allowed into its own penalty area beside the keeper: the
        striker, unless two teammates are in it already (a fallen one beside the keeper made
        the striker coming in the third robot, 6 of 9 penalties in a probe)."""
        if self.role is Role.STRIKER:
            return sum(in_own_area(x, y) for _, x, y, _ in self.teammates) < MAX_IN_AREA
        return self.role is Role.GOALKEEPER

    def kick_offset(self) -> tuple[float, float, float]:
        """Ball ahead (mm), ball beside the kick's line (mm), heading error to the aim (rad)."""
        lx, ly = self.ball_local()
        heading_error = math.remainder(self.aim() - self.pose.theta, math.tau)
        return lx, ly - self.kick_line().y, heading_error

    def kick_line(self) -> KickLine:
        """The kick to make here and where the ball must lie for it (`spqr.skills.kick`)."""
        return kick_line(self.ball_local()[1], self.params, self.near_opponent_goal())

    def near_opponent_goal(self) -> bool:
        return near_opponent_goal(self.ball)

    def command(self) -> MotionRequest:
        """The frame's motion request: the legs action's (standing when none runs), with
        the head action's angles."""
        request = self.legs or MotionRequest(MotionType.STAND, gait=self.gait)
        if self.head is not None:
            request.head_tilt, request.head_pan, request.head_nod = self.head
        return request
