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

    @property
    def code(self) -> int:
        """0 red, 1 blue: the team's code in the simulator's arrays, team messages and
        GameController packets (the one colour map; `TEAM_COLORS[code]` is the way back)."""
        return _TEAM_CODE[self]

    @property
    def opponent(self) -> TeamColor:
        return TEAM_COLORS[1 - _TEAM_CODE[self]]


TEAM_COLORS: tuple[TeamColor, ...] = tuple(TeamColor)
"""Every team colour, by code (red 0, blue 1)."""
_TEAM_CODE = {color: code for code, color in enumerate(TEAM_COLORS)}


class Penalty(str, Enum):
    """The 2005 four-legged penalties (the referee judges the first seven), and OTHER: a
    penalty of a newer league's GameController with no 2005 counterpart. How each maps to the
    packets' codes: docs/gamecontroller.md."""

    NONE = "none"
    BALL_HOLDING = "ball_holding"
    ILLEGAL_DEFENDER = "illegal_defender"
    GOALKEEPER_PUSHING = "goalkeeper_pushing"
    PLAYER_PUSHING = "player_pushing"
    LEAVING_THE_FIELD = "leaving_the_field"
    FALLEN = "fallen"  # the league's "request for pick-up": down and cannot rise
    ILLEGAL_DEFENSE = "illegal_defense"
    OBSTRUCTION = "obstruction"
    DAMAGE = "damage"
    OTHER = "other"


@dataclass(slots=True)
class PlayerInfo(Representation):
    """One robot's penalty and the seconds until it returns (0 when not penalised)."""

    penalty: Penalty = Penalty.NONE
    secs_till_unpenalized: float = 0.0


@dataclass(slots=True)
class TeamInfo(Representation):
    """A team's score, the goal it defends this half and its players (index = number - 1)."""

    color: TeamColor = TeamColor.RED
    score: int = 0
    defends_positive_x: bool = False
    players: list[PlayerInfo] = field(default_factory=list)

    @property
    def attack_sign(self) -> int:
        """+1 when this team attacks the goal at +x (global frame), else -1."""
        return -1 if self.defends_positive_x else 1

    def player(self, number: int) -> PlayerInfo:
        return self.players[number - 1]


@dataclass(slots=True)
class GameState(Representation):
    """The referee's published state: phase, half, clock, teams, kick-off and last event."""

    phase: GamePhase = GamePhase.INITIAL
    first_half: bool = True
    secs_remaining: float = 600.0
    kickoff_team: TeamColor = TeamColor.RED
    teams: list[TeamInfo] = field(default_factory=list)
    last_event: str = ""
    drop_in_team: TeamColor | None = None  # the team that last put the ball out
    secs_since_drop_in: float = -1.0  # since the last throw-in; -1 before the first

    def team(self, color: TeamColor) -> TeamInfo:
        return next(t for t in self.teams if t.color == color)

    def penalized(self, color: TeamColor, number: int) -> bool:
        """Whether that player serves a penalty (False when the state does not list it).
        A loop, not next() over a generator: every module of every robot asks each frame."""
        for team in self.teams:
            if team.color == color:
                return (len(team.players) >= number
                        and team.player(number).penalty is not Penalty.NONE)
        return False


class RefereeEventKind(str, Enum):
    PHASE = "phase"  # a new game state (detail: its name)
    GOAL = "goal"
    BALL_OUT = "ball_out"  # detail: where it left and the throw-in point
    PENALTY = "penalty"  # detail: the penalty
    RETURN = "return"  # a penalised robot back on the field (detail: its pose)
    PLACEMENT = "placement"  # manual kick-off placement in SET (detail: the pose)
    HALF_TIME = "half_time"


@dataclass(slots=True)
class RefereeEvent(Representation):
    """One decision of the referee, time-stamped in simulated seconds, for replays."""

    time: float = 0.0
    kind: RefereeEventKind = RefereeEventKind.PHASE
    team: TeamColor | None = None
    player: int = 0  # robot number, 0 when the event concerns no single robot
    detail: str = ""
