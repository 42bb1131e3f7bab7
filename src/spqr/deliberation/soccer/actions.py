"""The soccer actions of the plans: each runs while its exec place is marked, commanding the
legs or the head through the robot's `SoccerWorld`.

Legs actions are built from `spqr.skills` (walking to a point, the approach behind the
ball, the goalkeeper's arc), as the baseline is, so the plan team and the baseline differ in
how they decide, not in how they move. Head actions follow the legs: they end when no legs action runs, which
is what lets a fork of one legs and one head action join.
"""

from __future__ import annotations

import dataclasses
import math
from abc import ABC, abstractmethod
from functools import partial
from typing import ClassVar

from spqr.deliberation.pnp import Action, Registry
from spqr.deliberation.soccer.conditions import DANGER_DISTANCE, ball_dangerous, ball_in_zone, kickable
from spqr.deliberation.soccer.world import MOUTH_GUARD, SoccerWorld, by_side_line
from spqr.representations.coordination import Role, TeamBall
from spqr.representations.modeling import BallModel
from spqr.representations.motion import BlockType, MotionRequest, MotionType
from spqr.skills.head import look_at
from spqr.skills.kick import approach_point, final_approach
from spqr.skills.positions import OWN_GOAL, guard_position, home_position, legal_target
from spqr.skills.search import back_off, search
from spqr.skills.walk import walk_to

LEGS, HEAD = frozenset({"legs"}), frozenset({"head"})


class SoccerAction(Action):
    """An action bound to its robot's world."""

    def __init__(self, world: SoccerWorld, *params: str) -> None:
        super().__init__(*params)
        self.world = world


class LegsAction(SoccerAction, ABC):
    """Holds the legs while it runs; `walk` is this frame's command, `done` its end."""

    resources: ClassVar[frozenset[str]] = LEGS

    def start(self) -> None:
        self.world.legs_busy = True

    def step(self) -> None:
        if self.done():
            self.finished = True
            return
        self.world.legs = self.walk()

    def end(self) -> None:
        self.world.legs_busy = False

    interrupt = fail = end

    def resume(self) -> None:
        self.world.legs_busy = True

    def done(self) -> bool:
        return False

    @abstractmethod
    def walk(self) -> MotionRequest:
        """This frame's command for the legs."""


class TurnSearch(LegsAction):
    """Lost ball, reported (by a teammate, or on the centre spot after a goal): the striker
    walks towards it, stopping short of it and facing it; the others turn to face it where
    they stand. Nobody knows where it is: the baseline's search (look, turn a circle, go
    where it was last seen)."""

    SHORT_OF_BALL = 500.0  # mm: close enough for the camera to find it
    # mm: the own ball lost this close ahead may be at the chin; turning would carry it there
    # past the 3 s of ball holding (a probe: a striker turned to a teammate's ball with its own
    # at its chin, believed 280 mm ahead)
    OWN_BALL_REACH, OWN_BALL_AGE = 400.0, 8.0   # mm, s (older: a stale memory)

    def done(self) -> bool:
        return self.world.ball.known

    def walk(self) -> MotionRequest:
        w = self.world
        reported = w.reported_ball()
        # a ball at the feet (last seen there, or reported there) is under the camera: step
        # back until it is in view, or the robot holds it
        step_back = (back_off(w.pose, w.ball, w.gait, self.OWN_BALL_REACH)
                     if w.ball.age < self.OWN_BALL_AGE else None)
        if step_back is None and reported is not None:
            step_back = back_off(w.pose, BallModel(reported.x, reported.y), w.gait)
        if step_back is not None:
            return step_back
        if reported is not None:
            distance = math.hypot(reported.x - w.pose.x, reported.y - w.pose.y)
            keep = 1.0 if w.role is not Role.STRIKER else min(1.0, self.SHORT_OF_BALL / max(distance, 1.0))
            x = reported.x + keep * (w.pose.x - reported.x)
            y = reported.y + keep * (w.pose.y - reported.y)
            facing = math.atan2(reported.y - w.pose.y, reported.x - w.pose.x)
            x, y = legal_target(x, y, w.params, may_defend=w.may_defend)
            return walk_to(w.pose, x, y, heading=facing, gait=w.gait)
        return search(w.pose, w.ball, w.time, w.params)


class ApproachBall(LegsAction):
    """To the point behind the ball on the line of the aim, then slowly into the kick window."""

    def done(self) -> bool:
        return kickable(self.world)

    def walk(self) -> MotionRequest:
        w, p = self.world, self.world.params
        lx, ly, heading_error = w.kick_offset()
        if w.ball.age > p.kick_memory and math.hypot(lx, ly) < 300.0:
            # remembered at the feet, where the camera cannot see it: step back until it can
            return MotionRequest(MotionType.WALK, -100.0, 0.0, 0.0, gait=w.gait)
        if (request := final_approach(lx, ly, heading_error, w.kick_line(), p, w.gait)) is not None:
            return request
        aim = w.aim()
        x, y = approach_point(w.pose, w.ball, aim, p, lateral=w.kick_line().y)
        if w.role is Role.GOALKEEPER:
            return walk_to(w.pose, x, y, heading=aim, gait=w.gait)
        if by_side_line(w.ball):  # its spot lies within the side line's `MOUTH_GUARD`
            p = dataclasses.replace(p, line_margin=MOUTH_GUARD)
        return walk_to(w.pose, *legal_target(x, y, p, may_defend=w.may_defend), heading=aim)


class PassBall(ApproachBall):
    """The striker's pass: the approach aimed at the pass target, then the kick."""

    def start(self) -> None:
        super().start()
        self.kicked = False

    def done(self) -> bool:
        return self.kicked and not self.world.motion.busy

    def walk(self) -> MotionRequest:
        w = self.world
        if self.kicked:
            return MotionRequest(MotionType.STAND, gait=w.gait)
        if kickable(w):
            self.kicked = True
            return MotionRequest(MotionType.KICK, kick=w.kick_line().kick, gait=w.gait)
        return super().walk()


class GoToPassPosition(LegsAction):
    """The supporter to the pass target, facing the ball; done there."""

    def done(self) -> bool:
        w = self.world
        x, y = w.pass_target or (w.pose.x, w.pose.y)
        facing = math.atan2(w.ball.y - w.pose.y, w.ball.x - w.pose.x)
        return (math.hypot(x - w.pose.x, y - w.pose.y) < 200.0
                and abs(math.remainder(facing - w.pose.theta, math.tau)) < 0.5)

    def walk(self) -> MotionRequest:
        w = self.world
        x, y = legal_target(*(w.pass_target or (w.pose.x, w.pose.y)), w.params)
        return walk_to(w.pose, x, y, heading=math.atan2(w.ball.y - y, w.ball.x - x))


class ReceiveBall(LegsAction):
    """The supporter waits for the pass facing the ball: done when the ball is near, has
    stopped after a while, or after RECEIVE_WAIT seconds."""

    RECEIVE_WAIT: ClassVar[float] = 4.0

    def start(self) -> None:
        super().start()
        self.since = self.world.time

    def done(self) -> bool:
        w = self.world
        waited = w.time - self.since
        near = w.ball.known and math.hypot(*w.ball_local()) < 600.0
        stopped = w.ball.known and math.hypot(w.ball.vx, w.ball.vy) < 150.0 and waited > 1.5
        return near or stopped or waited > self.RECEIVE_WAIT

    def walk(self) -> MotionRequest:
        w = self.world
        turn = math.remainder(math.atan2(w.ball.y - w.pose.y, w.ball.x - w.pose.x)
                              - w.pose.theta, math.tau)
        return MotionRequest(MotionType.WALK, 0.0, 0.0, max(-1.0, min(1.0, 2.0 * turn)),
                             gait=w.gait)


class ClearBall(ApproachBall):
    """The keeper's approach: ends in the kick window, or when the ball is no longer near."""

    def done(self) -> bool:
        return kickable(self.world) or not ball_dangerous(self.world)


class GoToHome(LegsAction):
    """The defender's or supporter's position for this ball, facing the ball."""

    NUMBER: ClassVar[dict[str, int]] = {"defender": 3, "supporter": 4}

    def done(self) -> bool:
        return ball_in_zone(self.world)

    def walk(self) -> MotionRequest:
        w = self.world
        number = self.NUMBER.get(w.role.value, w.number)
        x, y = legal_target(*home_position(number, w.ball), w.params)
        return walk_to(w.pose, x, y, heading=math.atan2(w.ball.y - y, w.ball.x - x))


class GuardGoal(LegsAction):
    """The keeper on its arc between the ball and the goal centre, facing the ball; with no
    ball of its own, to the spot behind a teammate's near the goal (`reported_by_goal`)."""

    def done(self) -> bool:
        return ball_dangerous(self.world)

    def walk(self) -> MotionRequest:
        w = self.world
        if not w.ball.known and (reported := self.reported_by_goal()) is not None:
            told = w.with_ball(BallModel(reported.x, reported.y))
            if (step_back := back_off(w.pose, told.ball, w.gait)) is not None:
                return step_back   # at the feet, unseen: no hold guard counts a reported ball
            aim = told.aim()
            x, y = approach_point(w.pose, told.ball, aim, w.params, lateral=told.kick_line().y)
            return walk_to(w.pose, x, y, heading=aim, gait=w.gait)
        if not w.ball.known:
            x, y, heading = OWN_GOAL[0] + w.params.keeper_radius, 0.0, 0.0
        else:
            x, y = guard_position(w.ball, w.params)
            heading = math.atan2(w.ball.y - w.pose.y, w.ball.x - w.pose.x)
        if math.hypot(x - w.pose.x, y - w.pose.y) < 80.0 and not w.ball.known:
            return MotionRequest(MotionType.STAND, gait=w.gait)
        return walk_to(w.pose, x, y, heading=heading, gait=w.gait)

    def reported_by_goal(self) -> TeamBall | None:
        """A teammate's ball within `DANGER_DISTANCE` of the own goal: behind the keeper it is
        out of its camera's reach, and facing the field the keeper never saw it (development
        seed 3: 35 s with the ball resting 224 mm behind it). The keeper walks to where it
        would clear it from (`ClearBall`'s spot, the ball ahead in view), stepping back from
        one at its feet: the guard spot of a ball that near lies on the ball, and turning to
        it where it stands put it under the chin (at 150 mm the camera cannot see it; both
        drew ball-holding penalties, and so did walking round it into it, seed 6)."""
        reported = self.world.reported_ball()
        gx, gy = OWN_GOAL
        if reported is None or math.hypot(reported.x - gx, reported.y - gy) > DANGER_DISTANCE:
            return None
        return reported


class StaticAction(LegsAction, ABC):
    """A kick or a block: asked once, then the action lasts as long as the motion runs."""

    def start(self) -> None:
        super().start()
        self.asked = False

    def done(self) -> bool:
        return self.asked and not self.world.motion.busy

    def walk(self) -> MotionRequest:
        if self.asked:
            return MotionRequest(MotionType.STAND, gait=self.world.gait)
        self.asked = True
        return self.request()

    @abstractmethod
    def request(self) -> MotionRequest:
        """The kick or block to start."""


class Kick(StaticAction):
    """The precise centred short kick near the opponent goal, the power kick of the paw
    nearer the ball elsewhere."""

    def request(self) -> MotionRequest:
        return MotionRequest(MotionType.KICK, kick=self.world.kick_line().kick, gait=self.world.gait)


class Block(StaticAction):
    """A goalkeeper block to the side where the ball will cross the goal line."""

    def request(self) -> MotionRequest:
        w = self.world
        cross_y = w.ball.y + w.ball.vy * (OWN_GOAL[0] - w.ball.x) / min(w.ball.vx, -1.0)
        block = BlockType.LEFT if cross_y - w.pose.y > 120 else (
            BlockType.RIGHT if cross_y - w.pose.y < -120 else BlockType.CENTER)
        return MotionRequest(MotionType.BLOCK, block=block, gait=w.gait)


class HeadAction(SoccerAction, ABC):
    """Moves the head while a legs action runs; ends with it."""

    resources: ClassVar[frozenset[str]] = HEAD

    def step(self) -> None:
        if not self.world.legs_busy:
            self.finished = True
            return
        self.world.head = self.angles()

    @abstractmethod
    def angles(self) -> tuple[float, float, float]:
        """Head tilt, pan, nod for this frame."""


class ScanHead(HeadAction):
    """Sweep side to side, alternating far and near."""

    def angles(self) -> tuple[float, float, float]:
        t = self.world.time
        tilt, nod = (0.0, 0.15) if math.sin(t) > 0 else (-0.5, 0.0)
        return tilt, 1.4 * math.sin(2.0 * t), nod


class TrackBall(ScanHead):
    """Look at the ball while it is known, else where it is reported (`reported_ball`); scan when
    nobody knows where it is."""

    def angles(self) -> tuple[float, float, float]:
        w = self.world
        if w.ball.known:
            return look_at(*w.ball_local())
        reported = w.reported_ball()
        if reported is not None:
            return look_at(*w.pose.to_local(reported.x, reported.y))
        return super().angles()


class Sensing(SoccerAction):
    """A sensing action (`checkball`): ends at once; the guards on its ends decide."""


ACTIONS: dict[str, type[SoccerAction]] = {
    "turnsearch": TurnSearch, "approachball": ApproachBall, "clearball": ClearBall,
    "gotohome": GoToHome, "guardgoal": GuardGoal, "kick": Kick, "block": Block,
    "scanhead": ScanHead, "trackball": TrackBall, "passball": PassBall,
    "gotopassposition": GoToPassPosition, "receiveball": ReceiveBall,
}


def register_actions(registry: Registry, world: SoccerWorld) -> None:
    """Every soccer action bound to `world`; any other name (`check...`) is a sensing action."""
    for name, cls in ACTIONS.items():
        factory = partial(cls, world)
        factory.resources = cls.resources     # what verification and the registry read
        registry.action(name, factory)
    registry.default = lambda *params: Sensing(world, *params)
