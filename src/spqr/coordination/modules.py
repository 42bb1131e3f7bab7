"""The coordination module of the robot stack.

`role_assignment` turns this frame's pose, ball, game state and received team packets into
the `RoleAssignment`, the packet to broadcast and the team's freshest ball (`TeamBall`), and
carries the tokens of a two-robot play (`PlanSync`, from the plan module) in the packets.
The behaviours read the role (`coordinated_behavior` in `spqr.robot.baseline.modules`,
`plan_behavior` in `spqr.deliberation.soccer`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from spqr.coordination.config import CoordinationParams, coordination_params
from spqr.coordination.coordinator import Coordinator
from spqr.coordination.utility import Situation
from spqr.core import Blackboard, Module, register
from spqr.representations.coordination import (
    OutgoingTeamMessage,
    PlanSync,
    RoleAssignment,
    TeamBall,
    TeamMessages,
)
from spqr.representations.game import GameState, Penalty
from spqr.representations.modeling import BallModel, FrameInfo, PlayerIdentity, RobotPose
from spqr.representations.motion import MotionInfo, Posture


def referee_penalized(game: GameState, me: PlayerIdentity) -> frozenset[int]:
    """The teammates the referee's published state lists as penalized: every robot hears the
    GameController in the same frame, the radio only one latency later."""
    for team in game.teams:  # the first team of that colour, as `GameState.penalized` reads
        if team.color == me.team:
            return frozenset(n for n, info in enumerate(team.players, 1)
                             if n != me.number and info.penalty is not Penalty.NONE)
    return frozenset()


@register("role_assignment")
class RoleAssignmentProvider(Module):
    """Distributed dynamic role assignment (Iocchi, Nardi, Piaggio, Sgorbissa 2003).
    Parameters: `spqr.coordination.config.CoordinationParams`."""

    requires = (RobotPose, BallModel, PlayerIdentity, GameState, FrameInfo, MotionInfo, TeamMessages)
    provides = (RoleAssignment, OutgoingTeamMessage, TeamBall)
    uses = (PlanSync,)  # the plan module's play tokens, from the previous frame

    Params = CoordinationParams

    def __init__(self, params: CoordinationParams | None = None) -> None:
        super().__init__(params)
        self.config = self.params
        self.coordinator: Coordinator | None = None

    @classmethod
    def bind(cls, table: Mapping[str, Any], where: str) -> CoordinationParams:
        return coordination_params(dict(table), where)

    def update(self, bb: Blackboard) -> None:
        me, pose, ball, game = bb[PlayerIdentity], bb[RobotPose], bb[BallModel], bb[GameState]
        if self.coordinator is None:
            team = self.config.team_number if self.config.team_number >= 0 else me.team.code
            self.coordinator = Coordinator(team, me.number, self.config)
        seen = Situation(pose.x, pose.y, pose.theta, pose.deviation, ball.x, ball.y, ball.vx,
                           ball.vy, ball.age, pose.valid, game.penalized(me.team, me.number),
                           bb[MotionInfo].posture is Posture.FALLEN, ball.deviation)
        sync = bb.get(PlanSync)            # a play's tokens (last frame's plan module), if any
        self.coordinator.plan = sync.transport if sync is not None else None
        assignment, packet = self.coordinator.step(bb[FrameInfo].time, seen, self.packets(bb),
                                                   referee_penalized(game, me))
        bb[RoleAssignment] = assignment
        bb[OutgoingTeamMessage] = OutgoingTeamMessage(packet)
        bb[TeamBall] = self.coordinator.team_ball

    @staticmethod
    def packets(bb: Blackboard) -> list[bytes]:
        """This frame's packets; none when the match runs without a team network."""
        messages = bb.get(TeamMessages)
        return messages.packets if messages is not None else []

