"""The game state every robot reads, mirroring RoboCupGameControlData."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from spqr.core.representation import Representation


class GamePhase(str, Enum):
    INITIAL = "initial"
    READY = "ready"
    SET = "set"
    PLAYING = "playing"
    FINISHED = "finished"


class TeamColor(str, Enum):
    """Team marking colours; the red team defends the yellow goal in the first half."""

    RED = "red"
    BLUE = "blue"


class Penalty(str, Enum):
    NONE = "none"
    BALL_HOLDING = "ball_holding"
    ILLEGAL_DEFENDER = "illegal_defender"
    GOALKEEPER_PUSHING = "goalkeeper_pushing"
    PLAYER_PUSHING = "player_pushing"
    LEAVING_THE_FIELD = "leaving_the_field"
    FALLEN = "fallen"


@dataclass(slots=True)
class PlayerInfo(Representation):
    penalty: Penalty = Penalty.NONE
    secs_till_unpenalized: float = 0.0


@dataclass(slots=True)
class TeamInfo(Representation):
    color: TeamColor = TeamColor.RED
    score: int = 0
    defends_positive_x: bool = False
    players: list[PlayerInfo] = field(default_factory=list)


@dataclass(slots=True)
class GameState(Representation):
    """The referee's published state: phase, half, clock, teams, kick-off and last event."""

    phase: GamePhase = GamePhase.INITIAL
    first_half: bool = True
    secs_remaining: float = 600.0
    kickoff_team: TeamColor = TeamColor.RED
    teams: list[TeamInfo] = field(default_factory=list)
    last_event: str = ""

    def team(self, color: TeamColor) -> TeamInfo:
        return next(t for t in self.teams if t.color == color)
