"""Team play: the role this robot plays, and the team packets it receives and sends.

Packets stay raw bytes here: decoding, authentication and replay protection belong to the
coordination modules, so the network (UDP or the simulator's channel) only moves bytes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from spqr.core.representation import Representation
from spqr.representations.modeling import BALL_MEMORY


class Role(str, Enum):
    """The team roles of the seed (Iocchi et al. 2003); NONE for a robot without a role
    (penalized, fallen, lost, or more robots than roles)."""

    NONE = "none"
    GOALKEEPER = "goalkeeper"
    STRIKER = "striker"
    DEFENDER = "defender"
    SUPPORTER = "supporter"


@dataclass(slots=True)
class RoleAssignment(Representation):
    """This robot's role and its view of the whole team's assignment.

    `team_roles` lists (player number, role) for every live teammate including this robot;
    `utilities` are this robot's own utilities in [0, 1] in `Role` order (without NONE);
    `teammates` (player number, x, y, fallen) of every live teammate on the field as its
    newest message put it (team frame, mm): where the robots the camera does not see are.
    """

    slot = "roles"  # [modules] roles = "<module providing RoleAssignment>"

    role: Role = Role.NONE
    team_roles: list[tuple[int, Role]] = field(default_factory=list)
    utilities: list[float] = field(default_factory=list)
    live: list[int] = field(default_factory=list)
    teammates: list[tuple[int, float, float, bool]] = field(default_factory=list)

    def holder(self, role: Role) -> int | None:
        """The player number that plays `role` in this robot's view, or None."""
        return next((p for p, r in self.team_roles if r is role), None)


@dataclass(slots=True)
class TeamBall(Representation):
    """The team's ball (team frame, mm; `age` s since seen): this robot's own fused with its
    teammates' by covariance and age (`spqr.modeling.ball_fusion`); `player` saw the most
    certain of them; `deviation` the fused 1-sigma spread (mm)."""

    x: float = 0.0
    y: float = 0.0
    age: float = 1e6
    player: int = 0
    deviation: float = 0.0

    @property
    def known(self) -> bool:
        return self.age < BALL_MEMORY


@dataclass(slots=True)
class TeamMessages(Representation):
    """Team packets that arrived for this robot since its previous cognition frame."""

    packets: list[bytes] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {"packets": [p.hex() for p in self.packets]}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TeamMessages:
        return cls([bytes.fromhex(p) for p in data.get("packets", [])])


@dataclass(slots=True)
class OutgoingTeamMessage(Representation):
    """The packet this robot broadcasts this frame, or None when the rate limit holds it back."""

    data: bytes | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"data": None if self.data is None else self.data.hex()}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> OutgoingTeamMessage:
        raw = data.get("data")
        return cls(None if raw is None else bytes.fromhex(raw))


@dataclass(slots=True)
class PlanSync(Representation):
    """The token transport of the two-robot play this robot runs or listens for (the PNP
    `Transport` of `spqr.coordination.plan_tokens.PlanTokens`), None without one. Not a value
    but the queue the plan module and the role assignment share: the role assignment puts the
    tokens of accepted team packets in and carries the queued ones in its next packet."""

    transport: Any = None
